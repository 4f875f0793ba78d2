#include "layouts.hpp"

#include <algorithm>
#include <stdexcept>

namespace drycell::study {

uint64_t SplitMix64::next() {
  uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

uint64_t SplitMix64::below(uint64_t n) {
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // draws at or above this would favour small values
  uint64_t v;
  do v = next();
  while (v >= limit);
  return v % n;
}

uint64_t layout_seed(uint64_t study_seed, const std::string& level, int index) {
  uint64_t h = 0xCBF29CE484222325ull;  // FNV-1a over the level's name
  for (unsigned char c : level) h = (h ^ c) * 0x100000001B3ull;
  SplitMix64 g(study_seed ^ h);
  uint64_t s = g.next();
  for (int k = 0; k < index; ++k) s = g.next();
  return s;
}

Honeycomb honeycomb_of(const Layout& lay, double side, double gap) {
  Layout full = lay;
  full.removed.clear();
  return Honeycomb{honeycomb_interior(full, side, gap), honeycomb_neighbours(full, side, gap)};
}

namespace {

std::vector<int> interior_cells(const Honeycomb& h) {
  std::vector<int> c;
  for (size_t k = 0; k < h.interior.size(); ++k)
    if (h.interior[k]) c.push_back(static_cast<int>(k));
  return c;
}

bool touches(const Honeycomb& h, int a, int b) {
  return std::any_of(h.touching.begin(), h.touching.end(), [&](const auto& p) {
    return (p.first == a && p.second == b) || (p.first == b && p.second == a);
  });
}

// Depth-first over the interior cells in order, each taken or not.
bool enumerate(const Honeycomb& h, const std::vector<int>& cells, size_t from, int count, std::vector<int>& pick,
               std::vector<std::vector<int>>& out, size_t cap) {
  if (static_cast<int>(pick.size()) == count) {
    out.push_back(pick);
    return out.size() <= cap;
  }
  for (size_t k = from; k < cells.size(); ++k) {
    if (cells.size() - k < static_cast<size_t>(count) - pick.size()) break;
    if (std::any_of(pick.begin(), pick.end(), [&](int p) { return touches(h, p, cells[k]); })) continue;
    pick.push_back(cells[k]);
    const bool go_on = enumerate(h, cells, k + 1, count, pick, out, cap);
    pick.pop_back();
    if (!go_on) return false;
  }
  return true;
}

}  // namespace

std::vector<std::vector<int>> all_layouts(const Honeycomb& h, int count, size_t cap) {
  std::vector<std::vector<int>> out;
  std::vector<int> pick;
  if (!enumerate(h, interior_cells(h), 0, count, pick, out, cap)) out.clear();
  return out;
}

std::vector<int> draw_layout(const Honeycomb& h, int count, uint64_t seed,
                             const std::vector<std::vector<int>>& taken) {
  SplitMix64 g(seed);
  const auto all = all_layouts(h, count);
  if (!all.empty()) {
    std::vector<const std::vector<int>*> free;
    for (const auto& l : all)
      if (std::find(taken.begin(), taken.end(), l) == taken.end()) free.push_back(&l);
    if (free.empty())
      throw std::runtime_error("all " + std::to_string(all.size()) + " layouts of " + std::to_string(count) +
                               " non-touching interior pores are taken: ask for fewer layouts");
    return *free[g.below(free.size())];
  }
  const std::vector<int> candidates = interior_cells(h);
  for (int attempt = 0; attempt < 10000; ++attempt) {
    // A random order of the interior cells (Fisher-Yates), then each cell in
    // turn if it touches none taken so far.
    std::vector<int> order = candidates;
    for (size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[g.below(k)]);
    std::vector<int> pick;
    for (int c : order) {
      if (static_cast<int>(pick.size()) == count) break;
      if (std::none_of(pick.begin(), pick.end(), [&](int p) { return touches(h, p, c); })) pick.push_back(c);
    }
    if (static_cast<int>(pick.size()) < count) continue;
    std::sort(pick.begin(), pick.end());
    if (std::find(taken.begin(), taken.end(), pick) == taken.end()) return pick;
  }
  throw std::runtime_error("no new layout of " + std::to_string(count) + " non-touching interior pores after 10000 draws (" +
                           std::to_string(taken.size()) + " found): ask for fewer layouts");
}

}  // namespace drycell::study
