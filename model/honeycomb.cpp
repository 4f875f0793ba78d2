#include "honeycomb.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace drycell {
namespace {

constexpr double kSqrt3 = 1.7320508075688772;

// Centre-to-centre distance of neighbouring slots.
double pitch(double side, double gap) { return kSqrt3 * side + gap; }

}  // namespace

std::vector<Eigen::Vector2d> honeycomb_centres(const Layout& lay, double side, double gap) {
  const double dx = pitch(side, gap), dy = dx * kSqrt3 / 2;
  std::vector<Eigen::Vector2d> out;
  for (size_t r = 0; r < lay.row_counts.size(); ++r)
    for (int c = 0; c < lay.row_counts[r]; ++c)
      out.emplace_back(c * dx + (r % 2 ? 0.5 * dx : 0.0), r * dy);
  return out;
}

std::vector<std::pair<int, int>> honeycomb_neighbours(const Layout& lay, double side, double gap) {
  // Only slots in the same row or the rows next to it can touch: the
  // candidates are the next slot in the row and, in the row above, the two
  // slots beside this one's shifted column. Linear in the slot count (a
  // search over all pairs took minutes at 100,000 rows); the distance test
  // and the ascending (a, b) order are those of the search over all pairs.
  const auto cs = honeycomb_centres(lay, side, gap);
  const double dx = pitch(side, gap);
  std::vector<long> first(lay.row_counts.size() + 1, 0);  // first slot of each row
  for (size_t r = 0; r < lay.row_counts.size(); ++r) first[r + 1] = first[r] + lay.row_counts[r];
  std::vector<std::pair<int, int>> out;
  auto try_pair = [&](long a, long b) {
    if (std::abs((cs[a] - cs[b]).norm() - dx) < 1e-6 * dx) out.emplace_back(static_cast<int>(a), static_cast<int>(b));
  };
  for (size_t r = 0; r < lay.row_counts.size(); ++r)
    for (long c = 0; c < lay.row_counts[r]; ++c) {
      const long a = first[r] + c;
      if (c + 1 < lay.row_counts[r]) try_pair(a, a + 1);
      if (r + 1 == lay.row_counts.size()) continue;
      // Odd rows sit half a pitch right: above an even row's slot c are c-1 and c,
      // above an odd row's slot c are c and c+1.
      const long lo = r % 2 ? c : c - 1;
      for (long up = lo; up <= lo + 1; ++up)
        if (up >= 0 && up < lay.row_counts[r + 1]) try_pair(a, first[r + 1] + up);
    }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<bool> honeycomb_interior(const Layout& lay, double side, double gap) {
  const auto cs = honeycomb_centres(lay, side, gap);
  std::vector<int> count(cs.size(), 0);
  for (auto [a, b] : honeycomb_neighbours(lay, side, gap)) ++count[a], ++count[b];
  std::vector<bool> out(cs.size());
  for (size_t i = 0; i < cs.size(); ++i) out[i] = count[i] == 6;
  return out;
}

std::string check_pores(const Layout& lay, double side, double gap) {
  const auto interior = honeycomb_interior(lay, side, gap);
  const std::set<int> rem(lay.removed.begin(), lay.removed.end());
  if (rem.size() != lay.removed.size()) return "a cell is listed twice";
  for (int r : rem) {
    if (r < 0 || r >= static_cast<int>(interior.size()))
      return "cell " + std::to_string(r) + " does not exist (0.." + std::to_string(interior.size() - 1) + ")";
    if (!interior[r]) return "cell " + std::to_string(r) + " is on the tissue boundary";
  }
  for (auto [a, b] : honeycomb_neighbours(lay, side, gap))
    if (rem.count(a) && rem.count(b))
      return "pores " + std::to_string(a) + " and " + std::to_string(b) + " touch";
  return "";
}

}  // namespace drycell
