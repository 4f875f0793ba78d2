#pragma once
// Random pore layouts: which interior cells of a tissue are removed. Each
// layout has its own seed (derived from the study's seed, the level and the
// layout's index), so adding layouts or levels never changes the others, and
// any layout can be drawn again from its seed alone. The random numbers are
// our own splitmix64, not a standard-library distribution, so the layouts are
// the same with every compiler and library.
#include <cstdint>
#include <string>
#include <vector>

#include "model/geometry.hpp"

namespace drycell::study {

class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : s_(seed) {}
  uint64_t next();
  // Uniform in [0, n), n > 0, without modulo bias.
  uint64_t below(uint64_t n);

 private:
  uint64_t s_;
};

// The seed of layout `index` of level `level` in a study seeded `study_seed`.
uint64_t layout_seed(uint64_t study_seed, const std::string& level, int index);

// What the generator draws from: the tissue's slots, which are interior and
// which touch (model/geometry.hpp, the loader's own rules).
struct Honeycomb {
  std::vector<bool> interior;
  std::vector<std::pair<int, int>> touching;
};
Honeycomb honeycomb_of(const Layout& lay, double side, double gap);

// Every valid layout of `count` pores (sorted cells, in lexicographic order),
// or nothing when there are more than `cap` of them.
std::vector<std::vector<int>> all_layouts(const Honeycomb& h, int count, size_t cap = 2000000);

// `count` distinct non-touching interior cells, sorted, drawn with the
// generator seeded `seed`, uniformly among all valid layouts not in `taken`
// (when there are more than all_layouts' cap: by random sequential addition,
// cells in a random order, each kept if it touches none kept before).
// Throws std::runtime_error when no new layout exists (or none is found).
std::vector<int> draw_layout(const Honeycomb& h, int count, uint64_t seed,
                             const std::vector<std::vector<int>>& taken);

}  // namespace drycell::study
