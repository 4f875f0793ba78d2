#pragma once
// What a case will cost before it is built: particles, neighbour pairs and
// memory, from the geometry keys alone (no set-up, constant time), so the
// loader can refuse a case that would not fit before allocating anything.
#include <string>

#include "model/material.hpp"

namespace drycell {

struct SizeEstimate {
  double cells = 0;      // cells in the tissue, pores removed
  double particles = 0;  // wall and fluid particles
  double pairs = 0;      // neighbour-list entries (full lists: i sees j and j sees i)
  double bytes = 0;      // peak resident memory of a sweep (a dried state's checkpoint)
  std::string text() const;  // "N cells, N particles, N neighbour pairs, N MiB"
};

// Refused unless `--allow-large`: a run estimated above this much memory.
// 4 GiB (about 2.8 million particles): a hundred times the largest library
// case (the 39-cell paper tissue, ~26,000 particles, ~42 MiB at its peak),
// and what a laptop can still hold.
constexpr double kDefaultMemoryLimit = 4.0 * 1024 * 1024 * 1024;
// Refused always: the solver indexes particles and neighbour lists with
// 32-bit ints, so neither may reach 2^31.
constexpr double kIndexLimit = 2147483647.0;

SizeEstimate estimate_size(const Material& m, long per_side, double fluid_gap, double cells);

}  // namespace drycell
