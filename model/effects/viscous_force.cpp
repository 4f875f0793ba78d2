// SPH viscous force (paper eq. A.11):
// F_i = m_i sum_j m_j (mu_i + mu_j) v_ij / (rho_i rho_j) (1/Z) (1/r dW/dr).
#include <vector>

#include "effects.hpp"
#include "../omp_defs.hpp"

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
    const double mu2 = 2.0 * s.mat.mu * s.c.viscosity_scale;  // uniform viscosity: mu_i + mu_j
    const int n = p.size();
    // 1/rho once per particle, not once per pair.
    inv_rho_.resize(n);
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
    for (int i = 0; i < n; ++i) inv_rho_[i] = p.is_fluid(i) ? 1.0 / p.rho[i] : 0.0;
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
    for (int i = 0; i < n; ++i) {
      const int m = nb.sph_count(i);
      if (m == 0) continue;
      const int* J = nb.sph_j(i);
      const double* F = nb.sph_F(i);
      Eigen::Vector2d acc = Eigen::Vector2d::Zero();
      for (int k = 0; k < m; ++k) {
        const int j = J[k];
        acc += (p.mass[j] * inv_rho_[j] * F[k]) * (p.v.col(i) - p.v.col(j));
      }
      p.f.col(i) += mu2 * p.mass[i] * inv_rho_[i] / s.cells[p.cell[i]].Z * acc;
    }
  }
  // Viscous diffusion limit 0.125 h^2 rho / mu.
  double dt_limit(const State& s) const override { return 0.125 * s.h * s.h * s.mat.rho0 / (s.mat.mu * s.c.viscosity_scale); }

 private:
  std::vector<double> inv_rho_;
};

}  // namespace
std::unique_ptr<Effect> make_viscous_force() { return std::make_unique<ViscousForce>(); }
}  // namespace drycell::effects
