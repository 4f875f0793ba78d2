// SPH continuity for the 2-D density rho* = Z rho (paper eq. A.15), summed
// over fluid neighbours of the same cell with the neighbour's mass m_j
// (the paper prints m_i; decision D2).
#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

class Continuity final : public Effect {
 public:
  std::string_view name() const override { return "continuity"; }
  void request(NeighbourRequest& req, const State& s) const override {
    req.want(Family::FluidFluid, 2.0 * s.h);
  }
  void apply(State& s, const Neighbours& nb, double) override {
    auto& p = s.p;
    const int n = p.size();
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
    for (int i = 0; i < n; ++i) {
      const int m = nb.sph_count(i);
      const int* J = nb.sph_j(i);
      const double* F = nb.sph_F(i);  // (1/r) dW/dr of the pair, this step
      double sum = 0;
      for (int k = 0; k < m; ++k) {
        const int j = J[k];
        sum += p.mass[j] * F[k] * (p.v.col(i) - p.v.col(j)).dot(p.x.col(i) - p.x.col(j));
      }
      p.drho2d[i] += sum;
    }
  }
  bool velocity_rate() const override { return true; }
};

}  // namespace
std::unique_ptr<Effect> make_continuity() { return std::make_unique<Continuity>(); }
}  // namespace drycell::effects
