// SPH pressure force (paper eq. A.10):
// F_i = -m_i sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2) (1/Z) grad_i W_ij.
#include "../kernel.hpp"
#include "effects.hpp"

namespace drycell::effects {
namespace {

class PressureForce final : public Effect {
 public:
  std::string_view name() const override { return "pressure_force"; }
  void request(NeighbourRequest& req, const State& s) const override {
    req.want(Family::FluidFluid, 2.0 * s.h);
  }
  void apply(State& s, const Neighbours& nb, double) override {
    auto& p = s.p;
    const double h = s.h;
    const int n = p.size();
#pragma omp parallel for schedule(static) if (n > 2000)
    for (int i = 0; i < n; ++i) {
      if (!p.is_fluid(i)) continue;
      const double Pi_rho2 = p.pressure[i] / (p.rho[i] * p.rho[i]);
      Eigen::Vector2d acc = Eigen::Vector2d::Zero();
      for (const int* q = nb.begin(Family::FluidFluid, i); q != nb.end(Family::FluidFluid, i); ++q) {
        const int j = *q;
        const Eigen::Vector2d dx = p.x.col(i) - p.x.col(j);
        const double r = dx.norm();
        if (r >= 2.0 * h) continue;
        const double coef = p.mass[j] * (Pi_rho2 + p.pressure[j] / (p.rho[j] * p.rho[j]));
        acc += coef * kernel::dWdr_over_r(r, h) * dx;
      }
      p.f.col(i) -= p.mass[i] / s.cells[p.cell[i]].Z * acc;
    }
  }
};

}  // namespace
std::unique_ptr<Effect> make_pressure_force() { return std::make_unique<PressureForce>(); }
}  // namespace drycell::effects
