#include "geometry.hpp"

#include "tissue_outline.hpp"

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <algorithm>

namespace drycell {
namespace {

constexpr double kSqrt3 = 1.7320508075688772;

// Pointy-top hexagon vertices, counter-clockwise from the top.
Eigen::Vector2d vertex(const Eigen::Vector2d& c, double side, int q) {
  const double a = std::numbers::pi / 2 + q * std::numbers::pi / 3;
  return c + side * Eigen::Vector2d(std::cos(a), std::sin(a));
}

bool inside_with_margin(const Eigen::Vector2d& d, double apothem, double margin) {
  for (int q = 0; q < 6; ++q) {
    const double t = q * std::numbers::pi / 3;  // edge normals of a pointy-top hexagon
    if (d.x() * std::cos(t) + d.y() * std::sin(t) > apothem - margin + 1e-12 * apothem) return false;
  }
  return true;
}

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

bool fluid_fits(const Material& m, const Layout& lay) {
  // The lattice point at the centre is the last one a growing gap removes;
  // the same test and numbers as build_state's lattice.
  const double side = 0.5 * m.D0, x0 = side / lay.per_side, apothem = side * kSqrt3 / 2;
  return inside_with_margin(Eigen::Vector2d(0.0 * x0, 0.0 * x0), apothem, lay.fluid_gap * x0);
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

Constants make_constants(const Material& m, int per_side) {
  Constants c;
  const double side = 0.5 * m.D0;
  c.x0 = side / per_side;
  c.h0 = m.h0_factor * c.x0;
  // q: this spacing over the spacing the per-pair constants were set for.
  const double q = m.resolution_scaling ? static_cast<double>(m.reference_per_side) / per_side : 1.0;
  const double lj = m.lj_calibration * q * q;  // contact force must carry P x0 Z: f0 ~ x0^2
  c.f0_rf = m.f0_rf * lj;
  c.f0_rw = m.f0_rw * lj;
  c.f0_a = m.f0_a * lj;
  c.f0_rc = m.f0_rc * lj;
  c.k_wc = m.k_wc / q;       // per-element springs in series: k ~ 1/L
  c.gamma = m.gamma / q;     // per-element dashpots in series
  c.k_b = m.k_b / q;         // joint stiffness of a discrete rod ~ 1/L
  c.k_pectin = m.k_pectin * q;  // bonds per unit wall length ~ 1/x0
  c.r0_wf = c.x0;
  c.r0_ww = c.x0;
  c.r0_cc = m.Tp;
  c.wall_stiffness = m.G * m.Z0 * m.T0;
  return c;
}

State build_state(const Material& m, const Layout& lay) {
  State s;
  s.mat = m;
  s.c = make_constants(m, lay.per_side);
  const double side = 0.5 * m.D0, x0 = s.c.x0, apothem = side * kSqrt3 / 2;
  const auto centres = honeycomb_centres(lay, side, m.Tp);
  const std::set<int> removed(lay.removed.begin(), lay.removed.end());

  // Square fluid lattice, centred on the cell, kept fluid_gap x0 from the walls.
  std::vector<Eigen::Vector2d> lattice;
  const int half = lay.per_side + 2;
  for (int j = -half; j <= half; ++j)
    for (int i = -half; i <= half; ++i) {
      const Eigen::Vector2d d(i * x0, j * x0);
      if (inside_with_margin(d, apothem, lay.fluid_gap * x0)) lattice.push_back(d);
    }
  const int nw = 6 * lay.per_side, nf = static_cast<int>(lattice.size());
  // The loader refuses such a layout (fluid_fits); a cell without fluid has no pressure and no X/X0.
  if (nf == 0) throw std::invalid_argument("fluid_wall_gap leaves no fluid particle in a cell");
  int ncells = 0;
  for (size_t k = 0; k < centres.size(); ++k) ncells += removed.count(static_cast<int>(k)) ? 0 : 1;
  s.p.resize(ncells * (nw + nf));
  const double wall_mass = m.rho_wall * x0 * m.T0 * m.Z0;
  const double fluid_mass = m.rho0 * m.Z0 * x0 * x0;

  const auto interior = honeycomb_interior(lay, side, m.Tp);
  int at = 0;
  for (size_t slot = 0; slot < centres.size(); ++slot) {
    if (removed.count(static_cast<int>(slot))) continue;
    const int ci = static_cast<int>(s.cells.size());
    Cell c;
    c.slot = static_cast<int>(slot);
    c.on_boundary = !interior[slot];
    c.wall_begin = at;
    c.wall_count = nw;
    for (int q = 0; q < 6; ++q) {
      const Eigen::Vector2d a = vertex(centres[slot], side, q), b = vertex(centres[slot], side, q + 1);
      for (int t = 0; t < lay.per_side; ++t) {
        s.p.x.col(at) = a + (b - a) * (static_cast<double>(t) / lay.per_side);
        s.p.kind[at] = Kind::Wall;
        s.p.mass[at] = wall_mass;
        s.p.cell[at] = ci;
        ++at;
      }
    }
    c.fluid_begin = at;
    c.fluid_count = nf;
    for (const auto& d : lattice) {
      s.p.x.col(at) = centres[slot] + d;
      s.p.kind[at] = Kind::Fluid;
      s.p.mass[at] = fluid_mass;
      s.p.rho2d[at] = m.rho0 * m.Z0;
      s.p.rho[at] = m.rho0;
      s.p.pressure[at] = m.P_T;
      s.p.cell[at] = ci;
      ++at;
    }
    c.Z = c.Z_prev = m.Z0;
    c.P_T = m.P_T;
    c.Pi = m.Pi;
    c.wall_mass_fresh = wall_mass;
    c.L0.resize(nw);
    c.theta0.resize(nw);
    for (int e = 0; e < nw; ++e) {
      c.L0[e] = (s.p.x.col(c.wall(e + 1)) - s.p.x.col(c.wall(e))).norm();
      const Eigen::Vector2d e1 = s.p.x.col(c.wall(e)) - s.p.x.col(c.wall(e - 1));
      const Eigen::Vector2d e2 = s.p.x.col(c.wall(e + 1)) - s.p.x.col(c.wall(e));
      c.theta0[e] = std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2));
    }
    s.cells.push_back(std::move(c));
  }

  // Pectin bonds: wall particles of neighbouring cells that face each other
  // across the pectin gap (they are exactly T_p apart at set-up).
  if (s.cells.size() > 1) {
    for (size_t a = 0; a < s.cells.size(); ++a)
      for (size_t b = a + 1; b < s.cells.size(); ++b) {
        const Cell &ca = s.cells[a], &cb = s.cells[b];
        for (int i = ca.wall_begin; i < ca.wall_begin + ca.wall_count; ++i)
          for (int j = cb.wall_begin; j < cb.wall_begin + cb.wall_count; ++j) {
            const double r = (s.p.x.col(i) - s.p.x.col(j)).norm();
            if (r < m.Tp * (1 + 1e-6)) s.pectin.push_back({i, j, r});
          }
      }
  }
  record_tissue_polygons(s, lay, removed);
  // D0 of eq. A.12: the mean equivalent diameter of the set-up hexagons, so
  // that h = h0 at set-up (decision D17).
  s.D_setup = 0;
  for (Cell& c : s.cells) {
    double A2 = 0;
    for (int e = 0; e < c.wall_count; ++e) {
      const auto a = s.p.x.col(c.wall(e)), b = s.p.x.col(c.wall(e + 1));
      A2 += a.x() * b.y() - b.x() * a.y();
    }
    s.D_setup += std::sqrt(2.0 * std::abs(A2) / std::numbers::pi) / static_cast<double>(s.cells.size());
  }
  s.h = s.c.h0;
  return s;
}

}  // namespace drycell
