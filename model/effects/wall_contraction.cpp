// Wall contraction during drying (paper eq. A.8): a spring along each element
// pulling it to L'0 [1 - (a/b)(1 - X/X0)], L'0 its fresh equilibrium length.
// It acts only in dried states (X/X0 < 1), when L'0 is known.
#include <algorithm>
#include <cmath>

#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

double target_length(const State& s, const Cell& c, int e) {
  return c.L_turgid[e] * (1.0 - s.mat.a / s.mat.b * (1.0 - c.x_over_x0));
}

class WallContraction final : public Effect {
 public:
  std::string_view name() const override { return "wall_contraction"; }
  void apply(State& s, const Neighbours&, double) override {
    const double k = s.c.k_wc;
    const int nc = static_cast<int>(s.cells.size());
    // Fresh tissue: nothing contracts, so no parallel region (and barrier).
    if (std::none_of(s.cells.begin(), s.cells.end(), [](const Cell& c) { return c.x_over_x0 < 1.0; })) return;
#pragma omp parallel for schedule(static) if (nc > kOmpCells)
    for (int ci = 0; ci < nc; ++ci) {
      const Cell& c = s.cells[ci];
      if (c.x_over_x0 >= 1.0 || c.L_turgid.empty()) continue;
      for (int e = 0; e < c.wall_count; ++e) {
        const int a = c.wall(e), b = c.wall(e + 1);
        const Eigen::Vector2d d = s.p.x.col(b) - s.p.x.col(a);
        const double L = d.norm();
        const Eigen::Vector2d F = k * (L - target_length(s, c, e)) / L * d;  // on a
        s.p.f.col(a) += F;
        s.p.f.col(b) -= F;
      }
    }
  }
  std::optional<double> energy(const State& s, const Neighbours&) const override {
    double E = 0;
    for (const Cell& c : s.cells) {
      if (c.x_over_x0 >= 1.0 || c.L_turgid.empty()) continue;
      for (int e = 0; e < c.wall_count; ++e) {
        const double L = (s.p.x.col(c.wall(e + 1)) - s.p.x.col(c.wall(e))).norm();
        E += 0.5 * s.c.k_wc * std::pow(L - target_length(s, c, e), 2);
      }
    }
    return E;
  }
  bool wall_spring() const override { return true; }
  double dt_limit(const State& s) const override {
    double lim = std::numeric_limits<double>::infinity();
    for (const Cell& c : s.cells) {
      if (c.L_turgid.empty()) continue;  // listed in a dried scene: stiff from the first ramp step
      for (int e = 0; e < c.wall_count; ++e)
        lim = std::min(lim, 1.0 / std::sqrt(s.c.k_wc / s.p.mass[c.wall(e)]));
    }
    return lim;
  }
};

}  // namespace
std::unique_ptr<Effect> make_wall_contraction() { return std::make_unique<WallContraction>(); }
}  // namespace drycell::effects
