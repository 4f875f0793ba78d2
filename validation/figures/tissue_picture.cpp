// One tissue snapshot (reports/tissue.gp), from the state's final.xyz.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io/run_folder.hpp"
#include "report_figures.hpp"

namespace drycell::validation {
namespace fs = std::filesystem;

// File: block 0 the plot title and the number of fluid points (the script
// sizes the dots by it); block 1 the fluid particles (x_um, y_um); block 2 the
// walls, one closed ring per cell (its first point repeated), rings apart by
// a blank line. The extended-XYZ snapshot: line 1 the count, line 2 the
// header, then "kind x y z cell ..." (kind W or F) with a cell's wall
// particles consecutive and in ring order.
std::optional<Figure> tissue_picture(const CaseRun& run, const StateRow& state, std::string& why_not) {
  const std::string xyz = run.folder + "/" + state_folder_name(state.x_nominal) + "/final.xyz";
  std::ifstream in(xyz);
  if (!in) { why_not = "no snapshot " + xyz; return std::nullopt; }
  std::string line;
  std::getline(in, line), std::getline(in, line);
  std::vector<std::pair<double, double>> fluid;
  std::vector<std::vector<std::pair<double, double>>> rings;
  std::set<long> cells;
  long walls = 0, last_cell = -1;  // -1: the next wall particle starts a ring
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string kind;
    double x, y, z;
    long cell;
    if (!(f >> kind >> x >> y >> z >> cell)) continue;
    cells.insert(cell);
    x *= 1e6, y *= 1e6;  // micrometres
    if (kind == "F") fluid.push_back({x, y});
    if (kind != "W") { last_cell = -1; continue; }  // a ring ends at the first other line
    ++walls;
    if (rings.empty() || cell != last_cell) rings.emplace_back();
    rings.back().push_back({x, y});
    last_cell = cell;
  }
  if (walls == 0) { why_not = "no wall particles in " + xyz; return std::nullopt; }
  char xs[16];
  std::snprintf(xs, sizeof xs, "%.2f", state.x_nominal);
  const std::string title = run.name + "   X/X0 = " + xs + "   (" + std::to_string(cells.size()) + " cells: " +
                            std::to_string(walls) + " wall + " + std::to_string(fluid.size()) + " fluid particles)";
  Blocks b;
  b.block("title,fluid_points").row(title, fluid.size());
  b.block("x_um,y_um");
  for (const auto& [x, y] : fluid) b.row(x, y);
  b.block("x_um,y_um");
  for (size_t k = 0; k < rings.size(); ++k) {
    if (k) b.gap();
    for (const auto& [x, y] : rings[k]) b.row(x, y);
    b.row(rings[k].front().first, rings[k].front().second);
  }
  return Figure{"fig_tissue_" + run.name + "_" + xs, "tissue.gp", "replica",
                "Tissue picture: " + run.name + " at X/X0 = " + xs, b.str()};
}

}  // namespace drycell::validation
