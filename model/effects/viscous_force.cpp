// SPH viscous force (paper eq. A.11):
// F_i = m_i sum_j m_j (mu_i + mu_j) v_ij / (rho_i rho_j) (1/Z) (1/r dW/dr).
#include "../kernel.hpp"
#include "effects.hpp"

namespace drycell::effects {
namespace {

class ViscousForce final : public Effect {
 public:
  std::string_view name() const override { return "viscous_force"; }
  void request(NeighbourRequest& req, const State& s) const override {
    req.want(Family::FluidFluid, 2.0 * s.h);
  }
  void apply(State& s, const Neighbours& nb, double) override {
    auto& p = s.p;
    const double h = s.h, mu2 = 2.0 * s.mat.mu;  // uniform viscosity: mu_i + mu_j
    const int n = p.size();
#pragma omp parallel for schedule(static) if (n > 2000)
    for (int i = 0; i < n; ++i) {
      if (!p.is_fluid(i)) continue;
      Eigen::Vector2d acc = Eigen::Vector2d::Zero();
      for (const int* q = nb.begin(Family::FluidFluid, i); q != nb.end(Family::FluidFluid, i); ++q) {
        const int j = *q;
        const double r = (p.x.col(i) - p.x.col(j)).norm();
        if (r >= 2.0 * h) continue;
        acc += p.mass[j] * mu2 / (p.rho[i] * p.rho[j]) * kernel::dWdr_over_r(r, h) *
               (p.v.col(i) - p.v.col(j));
      }
      p.f.col(i) += p.mass[i] / s.cells[p.cell[i]].Z * acc;
    }
  }
  // Viscous diffusion limit 0.125 h^2 rho / mu.
  double dt_limit(const State& s) const override { return 0.125 * s.h * s.h * s.mat.rho0 / s.mat.mu; }
};

}  // namespace
std::unique_ptr<Effect> make_viscous_force() { return std::make_unique<ViscousForce>(); }
}  // namespace drycell::effects
