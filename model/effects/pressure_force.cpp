// SPH pressure force (paper eq. A.10):
// F_i = -m_i sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2) (1/Z) grad_i W_ij.
#include <vector>

#include "effects.hpp"
#include "../omp_defs.hpp"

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
    const int n = p.size();
    // P/rho^2 once per particle, not once per pair.
    p_over_rho2_.resize(n);
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
    for (int i = 0; i < n; ++i)
      p_over_rho2_[i] = p.is_fluid(i) ? p.pressure[i] / (p.rho[i] * p.rho[i]) : 0.0;
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
    for (int i = 0; i < n; ++i) {
      const int m = nb.sph_count(i);
      if (m == 0) continue;
      const int* J = nb.sph_j(i);
      const double* F = nb.sph_F(i);
      const double Pi_rho2 = p_over_rho2_[i];
      Eigen::Vector2d acc = Eigen::Vector2d::Zero();
      for (int k = 0; k < m; ++k) {
        const int j = J[k];
        acc += (p.mass[j] * (Pi_rho2 + p_over_rho2_[j]) * F[k]) * (p.x.col(i) - p.x.col(j));
      }
      p.f.col(i) -= p.mass[i] / s.cells[p.cell[i]].Z * acc;
    }
  }

 private:
  std::vector<double> p_over_rho2_;
};

}  // namespace
std::unique_ptr<Effect> make_pressure_force() { return std::make_unique<PressureForce>(); }
}  // namespace drycell::effects
