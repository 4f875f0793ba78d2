// Fluid cohesion, not in the paper (decision D30): the pairwise force of
// Tartakovsky & Meakin (2005, Phys. Rev. E 72, 026301) between fluid
// particles of a cell, F_i = sum_j s cos(3 pi r/(2 H)) e_ij, H = 2h,
// e_ij = (x_i - x_j)/r: repulsive for r < H/3, attractive for H/3 < r < H.
// Why: a dried cell rests near zero pressure, and SPH in tension pairs its
// particles (docs/consistency.md). The pairs carry a tension P_c (their
// virial on a square lattice of the fluid's own spacing is -P_c), so the
// SPH pressure of a free fluid rests at +P_c, in compression, where SPH is
// stable; the core repels pairs. It grows in with drying (nothing in the
// fresh, turgid state; full from X/X0 = 0.8 down) so the fresh state is the
// paper's.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

constexpr double kOnsetSpan = 0.2;  // full strength once X/X0 has fallen by this much

// cos(3 pi q / 2) on q = r/H in [0, 1), as a table of cubic Hermite pieces
// (values and slopes exact at the nodes). Why: in a dried state the cosine
// was 40 % of a paper tissue's step (perf, grape dense at 16 a side in 0.8);
// the table's piece costs a fraction of libm's cos. Its error is at most
// (3 pi/2)^4 / (384 N^4) = 1.2e-12 of the force scale (test
// FluidCohesion.ShapeTableIsTheCosine), far below anything the run resolves.
class ShapeTable {
 public:
  static constexpr int kPieces = 1024;
  ShapeTable() {
    constexpr double w = 1.5 * std::numbers::pi;
    for (int k = 0; k < kPieces; ++k) {
      const double q0 = static_cast<double>(k) / kPieces, q1 = static_cast<double>(k + 1) / kPieces;
      const double f0 = std::cos(w * q0), f1 = std::cos(w * q1);
      const double d0 = -w * std::sin(w * q0) / kPieces, d1 = -w * std::sin(w * q1) / kPieces;
      c_[k] = {f0, d0, 3 * (f1 - f0) - 2 * d0 - d1, 2 * (f0 - f1) + d0 + d1};
    }
  }
  // The shape at r (0 from r = H on); inline so the pair loop pays no call.
  double at(double r, double H) const { return r < H ? (*this)(r / H) : 0.0; }
  double operator()(double q) const {
    const double u = q * kPieces;
    const int k = static_cast<int>(u);
    const double t = u - k;
    const auto& c = c_[k];
    return c[0] + t * (c[1] + t * (c[2] + t * c[3]));
  }

 private:
  std::array<std::array<double, 4>, kPieces> c_;
};

const ShapeTable& shape_table() {
  static const ShapeTable table;
  return table;
}

}  // namespace

double cohesion_shape(double r, double H) { return shape_table().at(r, H); }

namespace {

double onset(double x_over_x0) { return std::clamp((1.0 - x_over_x0) / kOnsetSpan, 0.0, 1.0); }

// sum_j r_j f(r_j) over the neighbours of one point of a square lattice of
// spacing dx (negative: the lattice sits in the attractive range).
double lattice_virial(double dx, double H) {
  double v = 0;
  const int reach = static_cast<int>(H / dx) + 1;
  for (int u = -reach; u <= reach; ++u)
    for (int w = -reach; w <= reach; ++w)
      if (u != 0 || w != 0) {
        const double r = dx * std::hypot(u, w);
        v += r * cohesion_shape(r, H);
      }
  return v;
}

class FluidCohesion final : public Effect {
 public:
  std::string_view name() const override { return "fluid_cohesion"; }
  void request(NeighbourRequest& req, const State& s) const override {
    req.want(Family::FluidFluid, 2.0 * s.h);
  }
  void apply(State& s, const Neighbours& nb, double) override {
    auto& p = s.p;
    const int n = p.size();
    const double unit = unit_strength(s);  // s per (P_c Z), 0 if nothing to do
    if (unit == 0) return;
    const double H = 2.0 * s.h;
    const ShapeTable& shape = shape_table();
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
    for (int i = 0; i < n; ++i) {
      const int m = nb.sph_count(i);
      if (m == 0) continue;
      const Cell& cell = s.cells[p.cell[i]];
      const double g = onset(cell.x_over_x0);
      if (g == 0) continue;
      const int* J = nb.sph_j(i);
      const double* R = nb.sph_r(i);  // |x_i - x_j|, the same value d.norm() gives
      Eigen::Vector2d acc = Eigen::Vector2d::Zero();
      for (int k = 0; k < m; ++k) {
        const double r = R[k];
        if (r > 0) acc += (shape.at(r, H) / r) * (p.x.col(i) - p.x.col(J[k]));
      }
      p.f.col(i) += (g * unit * s.mat.cohesion_pressure * cell.Z) * acc;
    }
  }

  // A pair force of slope |ds f/dr| <= s 3 pi/(2H) on ~(2h/dx)^2 pi
  // neighbours: the acoustic-like limit 1/omega of that spring on a fluid
  // particle (a few 1e-7 s at quick resolution, far above the fluid's own).
  double dt_limit(const State& s) const override {
    const double unit = unit_strength(s);
    double zmax = 0, mmin = std::numeric_limits<double>::infinity();
    for (const Cell& c : s.cells) zmax = std::max(zmax, c.Z);
    for (int i = 0; i < s.p.size(); ++i)
      if (s.p.is_fluid(i)) mmin = std::min(mmin, s.p.mass[i]);
    if (unit == 0 || !std::isfinite(mmin)) return std::numeric_limits<double>::infinity();
    const double H = 2.0 * s.h, dx = std::sqrt(s.mean_fluid_area());
    const double neighbours = std::numbers::pi * (H / dx) * (H / dx);
    const double k = unit * s.mat.cohesion_pressure * zmax * 1.5 * std::numbers::pi / H * neighbours;
    return 1.0 / std::sqrt(k / mmin);
  }

 private:
  // s / (P_c Z) from the lattice virial: (1/(4a)) s sum r f = -P_c Z, a = dx^2.
  static double unit_strength(const State& s) {
    const double a = s.mean_fluid_area();
    if (a == 0) return 0;
    const double v = lattice_virial(std::sqrt(a), 2.0 * s.h);
    return v < 0 ? -4.0 * a / v : 0;
  }
};

}  // namespace
std::unique_ptr<Effect> make_fluid_cohesion() { return std::make_unique<FluidCohesion>(); }
}  // namespace drycell::effects
