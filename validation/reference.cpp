#include "reference.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include "fccp.hpp"
#include <map>
#include <sstream>
#include <stdexcept>

namespace drycell::validation {
namespace fs = std::filesystem;

double RefCurve::at(double xq) const {
  if (x.empty()) return NAN;
  // Curves may be listed in either direction of x.
  std::vector<std::pair<double, double>> pts;
  for (size_t k = 0; k < x.size(); ++k) pts.emplace_back(x[k], value[k]);
  std::sort(pts.begin(), pts.end());
  if (xq < pts.front().first - 1e-12 || xq > pts.back().first + 1e-12) return NAN;
  for (size_t k = 1; k < pts.size(); ++k)
    if (xq <= pts[k].first + 1e-12) {
      const double t = (xq - pts[k - 1].first) / (pts[k].first - pts[k - 1].first);
      return pts[k - 1].second + t * (pts[k].second - pts[k - 1].second);
    }
  return pts.back().second;
}

RefCurve load_curve(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  RefCurve c;
  c.file = path;
  std::map<std::string, std::string> meta;
  std::string line;
  int lineno = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto colon = line.find(':');
      if (colon == std::string::npos) continue;
      auto trim = [](std::string s) {
        s.erase(0, s.find_first_not_of(" #\t"));
        s.erase(s.find_last_not_of(" \t\r") + 1);
        return s;
      };
      meta[trim(line.substr(0, colon))] = trim(line.substr(colon + 1));
      continue;
    }
    if (!header_seen) {
      if (line.rfind("x_over_x0,value", 0) != 0)
        throw std::runtime_error(path + ": line " + std::to_string(lineno) + ": header must be x_over_x0,value[,band]");
      header_seen = true;
      continue;
    }
    std::stringstream ss(line);
    std::string a, b, d;
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    std::getline(ss, d, ',');
    // Every field a finite number (strtod reads "nan" and "inf"; a band of
    // "0.o5" would otherwise read as the default band).
    auto number = [&](const std::string& t, const char* what) {
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (t.empty() || *end || !std::isfinite(v))
        throw std::runtime_error(path + ": line " + std::to_string(lineno) + ": " + what + " '" + t +
                                 "' is not a finite number");
      return v;
    };
    const double xv = number(a, "x_over_x0"), vv = number(b, "value");
    const double band = d.empty() ? NAN : number(d, "band");
    if (xv < 0 || xv > 1)
      throw std::runtime_error(path + ": line " + std::to_string(lineno) + ": x_over_x0 must be within 0..1");
    if (band < 0) throw std::runtime_error(path + ": line " + std::to_string(lineno) + ": band must not be negative");
    c.x.push_back(xv);
    c.value.push_back(vv);
    c.band.push_back(band);
  }
  for (const char* k : {"source", "figure", "material", "quantity"})
    if (!meta.count(k)) throw std::runtime_error(path + ": header: '# " + std::string(k) + ": ...' is missing");
  c.source = meta["source"], c.figure = meta["figure"], c.material = meta["material"], c.quantity = meta["quantity"];
  if (c.x.size() < 2) throw std::runtime_error(path + ": a curve needs at least two points");
  return c;
}

Reference load_reference(const std::string& dir) {
  Reference r;
  {
    const std::string p = dir + "/literature_points.csv";
    io::CSVReader<8, io::trim_chars<' '>, io::no_quote_escape<','>> in(p);
    in.read_header(io::ignore_extra_column, "source", "material", "drying", "quantity", "x_over_x0", "value", "kind",
                   "where_stated");
    std::string s, m, dr, q, k, w;
    double x, v;
    while (in.read_row(s, m, dr, q, x, v, k, w)) r.points.push_back({s, m, q, k, x, v});
  }
  {
    const std::string p = dir + "/literature_trends.csv";
    io::CSVReader<7, io::trim_chars<' '>, io::no_quote_escape<','>> in(p);
    in.read_header(io::ignore_extra_column, "source", "material", "drying", "quantity", "x_range", "direction",
                   "where_stated");
    std::string s, m, dr, q, xr, d, w;
    while (in.read_row(s, m, dr, q, xr, d, w)) r.trends.push_back({s, m, q, xr, d});
  }
  {
    const std::string p = dir + "/paper_claims.csv";
    io::CSVReader<3, io::trim_chars<' '>, io::no_quote_escape<','>> in(p);
    in.read_header(io::ignore_extra_column, "id", "claim", "where_stated");
    int id;
    std::string c, w;
    while (in.read_row(id, c, w)) r.claims.emplace_back(id, c);
  }
  if (fs::exists(dir + "/curves"))
    for (const auto& e : fs::directory_iterator(dir + "/curves"))
      if (e.path().extension() == ".csv") r.curves.push_back(load_curve(e.path().string()));
  std::sort(r.curves.begin(), r.curves.end(), [](const RefCurve& a, const RefCurve& b) { return a.file < b.file; });
  return r;
}

}  // namespace drycell::validation
