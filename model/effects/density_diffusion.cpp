// Density diffusion (delta-SPH, Molteni & Colagrossi 2009, Comput. Phys.
// Commun. 180, 861), not in the paper:
// drho*_i/dt += delta h c sum_j 2 (rho*_j - rho*_i) (-(1/r) dW/dr) m_j/rho*_j,
// c = sqrt(7 K/rho0), delta = 0.1. The continuity equation carries density
// noise (a fresh quick tissue holds particles from -0.26 to +1.2 MPa around
// its 200 kPa); particles it leaves in tension pair up once a dried cell
// sits near zero pressure (docs/consistency.md). The term is a diffusion of
// rho*: it vanishes on a uniform density, moves no mass (rho* and m are
// integrated apart) and is symmetric, so it cannot drive a flow.
#include <cmath>

#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

constexpr double kDelta = 0.1;  // the value DualSPHysics and most delta-SPH work use

class DensityDiffusion final : public Effect {
 public:
  std::string_view name() const override { return "density_diffusion"; }
  void request(NeighbourRequest& req, const State& s) const override {
    req.want(Family::FluidFluid, 2.0 * s.h);
  }
  void apply(State& s, const Neighbours& nb, double) override {
    auto& p = s.p;
    const int n = p.size();
    const double k = 2.0 * kDelta * s.h * std::sqrt(7.0 * s.mat.K / s.mat.rho0);
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
    for (int i = 0; i < n; ++i) {
      const int m = nb.sph_count(i);
      const int* J = nb.sph_j(i);
      const double* F = nb.sph_F(i);
      double sum = 0;
      for (int q = 0; q < m; ++q) {
        const int j = J[q];
        sum -= (p.rho2d[j] - p.rho2d[i]) * F[q] * p.mass[j] / p.rho2d[j];
      }
      p.drho2d[i] += k * sum;
    }
  }
  // Explicit diffusion: dt < 0.25 h^2 / D with D = delta h c.
  double dt_limit(const State& s) const override {
    return 0.25 * s.h / (kDelta * std::sqrt(7.0 * s.mat.K / s.mat.rho0));
  }
};

}  // namespace
std::unique_ptr<Effect> make_density_diffusion() { return std::make_unique<DensityDiffusion>(); }
}  // namespace drycell::effects
