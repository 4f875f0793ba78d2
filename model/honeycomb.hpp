#pragma once
// The honeycomb a tissue is laid out on: the cell slots, which of them touch,
// and which may be removed as pores. Geometry only, no particles.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace drycell {

struct Layout {
  int per_side = 16;              // wall particles per hexagon side (n_w = 6 k)
  double fluid_gap = 1.0;         // eps0: fluid kept this many x0 from the wall
  std::vector<int> row_counts{1}; // cells per row, bottom row first
  std::vector<int> removed;       // indices (row-major) of cells left out: pores
};

// Full honeycomb: centre of every cell slot, row-major, before removal.
std::vector<Eigen::Vector2d> honeycomb_centres(const Layout& lay, double side, double gap);
// Pairs (a, b), a < b, of slots whose cells share a wall in the full honeycomb.
std::vector<std::pair<int, int>> honeycomb_neighbours(const Layout& lay, double side, double gap);
// Slots with all six neighbours present in the full honeycomb.
std::vector<bool> honeycomb_interior(const Layout& lay, double side, double gap);
// Empty string if the removed cells are valid pores (interior, not touching).
std::string check_pores(const Layout& lay, double side, double gap);

}  // namespace drycell
