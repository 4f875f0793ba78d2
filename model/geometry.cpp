#include "geometry.hpp"

#include "honeycomb.hpp"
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

}  // namespace

bool fluid_fits(const Material& m, const Layout& lay) {
  // The lattice point at the centre is the last one a growing gap removes;
  // the same test and numbers as build_state's lattice.
  const double side = 0.5 * m.D0, x0 = side / lay.per_side, apothem = side * kSqrt3 / 2;
  return inside_with_margin(Eigen::Vector2d(0.0 * x0, 0.0 * x0), apothem, lay.fluid_gap * x0);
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
