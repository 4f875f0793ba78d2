// Neo-Hookean stiffness of each wall element (paper eq. A.2), acting along
// the element between ring neighbours.
#include <cmath>

#include "../neo_hookean.hpp"
#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

class WallStiffness final : public Effect {
 public:
  std::string_view name() const override { return "wall_stiffness"; }
  void apply(State& s, const Neighbours&, double) override {
    const double k = s.c.wall_stiffness;
    const int nc = static_cast<int>(s.cells.size());
#pragma omp parallel for schedule(static) if (nc > kOmpCells)
    for (int ci = 0; ci < nc; ++ci) {
      const Cell& c = s.cells[ci];
      for (int e = 0; e < c.wall_count; ++e) {
        const int a = c.wall(e), b = c.wall(e + 1);
        const Eigen::Vector2d d = s.p.x.col(b) - s.p.x.col(a);
        const double L = d.norm();
        const Eigen::Vector2d F = k * neo_hookean::tension(L / c.L0[e]) / L * d;  // on a, towards b
        s.p.f.col(a) += F;
        s.p.f.col(b) -= F;
      }
    }
  }
  std::optional<double> energy(const State& s, const Neighbours&) const override {
    double E = 0;
    for (const Cell& c : s.cells)
      for (int e = 0; e < c.wall_count; ++e) {
        const double L = (s.p.x.col(c.wall(e + 1)) - s.p.x.col(c.wall(e))).norm();
        E += s.c.wall_stiffness * neo_hookean::energy_over_stiffness(L / c.L0[e], c.L0[e]);
      }
    return E;
  }
  // Ring of springs: omega_max = 2 sqrt(k_eff/m); leapfrog needs dt < 2/omega.
  bool wall_spring() const override { return true; }
  double dt_limit(const State& s) const override {
    double lim = std::numeric_limits<double>::infinity();
    for (const Cell& c : s.cells)
      for (int e = 0; e < c.wall_count; ++e) {
        const int a = c.wall(e);
        const double lam = (s.p.x.col(c.wall(e + 1)) - s.p.x.col(a)).norm() / c.L0[e];
        const double keff = s.c.wall_stiffness * std::abs(neo_hookean::stiffness(lam)) / c.L0[e];
        lim = std::min(lim, 1.0 / std::sqrt(keff / s.p.mass[a]));
      }
    return lim;
  }
};

}  // namespace
std::unique_ptr<Effect> make_wall_stiffness() { return std::make_unique<WallStiffness>(); }
}  // namespace drycell::effects
