#pragma once
// Builds the set-up state: hexagonal cells (wall rings with a square fluid
// lattice inside) arranged as one cell or as a honeycomb tissue.
#include <string>
#include <vector>

#include "state.hpp"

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

// False if fluid_gap leaves no fluid lattice point inside a cell (build_state would make a cell without fluid).
bool fluid_fits(const Material& m, const Layout& lay);

// Derived constants for a material at a resolution (decisions D4, D5).
Constants make_constants(const Material& m, int per_side);

State build_state(const Material& m, const Layout& lay);

}  // namespace drycell
