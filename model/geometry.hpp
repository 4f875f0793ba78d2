#pragma once
// Builds the set-up state: hexagonal cells (wall rings with a square fluid
// lattice inside) arranged as one cell or as a honeycomb tissue (its slots
// and pores: honeycomb.hpp).
#include <string>
#include <vector>

#include "honeycomb.hpp"
#include "state.hpp"

namespace drycell {

// False if fluid_gap leaves no fluid lattice point inside a cell (build_state would make a cell without fluid).
bool fluid_fits(const Material& m, const Layout& lay);

// Derived constants for a material at a resolution (decisions D4, D5).
Constants make_constants(const Material& m, int per_side);

State build_state(const Material& m, const Layout& lay);

}  // namespace drycell
