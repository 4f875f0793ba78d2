#pragma once
// Literature reference data (reference_data/): stated points, stated
// directions, digitised curves, and the paper's claims about its model.
#include <string>
#include <vector>

namespace drycell::validation {

struct RefPoint {
  std::string source, material, quantity, kind;
  double x = 0, value = 0;
};

struct RefTrend {
  std::string source, material, quantity, x_range, direction;
};

struct RefCurve {
  std::string file, source, figure, material, quantity;
  std::vector<double> x, value, band;
  double at(double xq) const;  // linear interpolation; NaN outside the curve
};

struct Reference {
  std::vector<RefPoint> points;
  std::vector<RefTrend> trends;
  std::vector<RefCurve> curves;
  std::vector<std::pair<int, std::string>> claims;
};

// Throws std::runtime_error naming the file and line for malformed data.
Reference load_reference(const std::string& dir);
RefCurve load_curve(const std::string& path);

}  // namespace drycell::validation
