#include "tissue_outline.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace drycell {
namespace {

double angle_about(const Eigen::Vector2d& c, const Eigen::Vector2d& p) { return std::atan2(p.y() - c.y(), p.x() - c.x()); }

// The contiguous arc of ring positions flagged `mine`, starting after the
// last unflagged position, in ring (counter-clockwise) order.
std::vector<int> arc(const Cell& c, const std::vector<bool>& mine) {
  std::vector<int> out;
  const int n = c.wall_count;
  int start = -1;
  for (int q = 0; q < n; ++q)
    if (mine[q] && !mine[(q - 1 + n) % n]) { start = q; break; }
  if (start < 0) return out;
  for (int k = 0; k < n && mine[(start + k) % n]; ++k) out.push_back(c.wall_begin + (start + k) % n);
  return out;
}

}  // namespace

void record_tissue_polygons(State& s, const Layout& lay, const std::set<int>& removed) {
  if (s.cells.size() < 2) return;
  const double side = 0.5 * s.mat.D0, tp = s.mat.Tp;
  const auto centres = honeycomb_centres(lay, side, tp);
  std::vector<bool> bonded(s.p.size(), false);
  for (const auto& b : s.pectin) bonded[b.k] = bonded[b.m] = true;

  // Pores: wall particles of neighbour cells within T_p of the removed hexagon.
  std::vector<bool> pore_facing(s.p.size(), false);
  for (int slot : removed) {
    const Eigen::Vector2d c = centres[slot];
    Pore pore;
    pore.slot = slot;
    std::vector<std::pair<double, int>> pts;
    const double apothem = side * std::sqrt(3.0) / 2;
    for (const Cell& cell : s.cells) {
      if ((centres[cell.slot] - c).norm() > 1.01 * (2 * apothem + tp)) continue;
      for (int i = cell.wall_begin; i < cell.wall_begin + cell.wall_count; ++i) {
        // Distance from the removed hexagon's boundary, measured along the
        // six edge normals (pointy-top hexagon).
        const Eigen::Vector2d d = s.p.x.col(i) - c;
        double out = -1e30;
        for (int q = 0; q < 6; ++q) {
          const double t = q * M_PI / 3;
          out = std::max(out, d.x() * std::cos(t) + d.y() * std::sin(t) - apothem);
        }
        if (out < tp * 1.01) pts.emplace_back(angle_about(c, s.p.x.col(i)), i);
      }
    }
    std::sort(pts.begin(), pts.end());
    for (auto [a, i] : pts) pore.boundary.push_back(i), pore_facing[i] = true;
    s.pores.push_back(std::move(pore));
  }

  // Outline: per boundary cell, the arc of wall particles with no pectin bond
  // and not facing a pore; cells taken counter-clockwise about the tissue centre.
  Eigen::Vector2d mid = Eigen::Vector2d::Zero();
  for (const Cell& c : s.cells) mid += centres[c.slot];
  mid /= static_cast<double>(s.cells.size());
  std::vector<std::pair<double, int>> order;
  for (size_t k = 0; k < s.cells.size(); ++k)
    if (s.cells[k].on_boundary) order.emplace_back(angle_about(mid, centres[s.cells[k].slot]), static_cast<int>(k));
  std::sort(order.begin(), order.end());
  for (auto [a, k] : order) {
    const Cell& c = s.cells[k];
    std::vector<bool> free(c.wall_count);
    for (int q = 0; q < c.wall_count; ++q) free[q] = !bonded[c.wall_begin + q] && !pore_facing[c.wall_begin + q];
    for (int i : arc(c, free)) s.outline.push_back(i);
  }
}

}  // namespace drycell
