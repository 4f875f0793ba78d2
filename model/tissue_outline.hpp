#pragma once
// Set-up of the tissue-level polygons: each pore's boundary and the tissue
// outline, as ordered lists of wall particles (recorded once; the polygons
// then deform with the particles).
#include <set>
#include <vector>

#include "honeycomb.hpp"
#include "state.hpp"

namespace drycell {

void record_tissue_polygons(State& s, const Layout& lay, const std::set<int>& removed);

}  // namespace drycell
