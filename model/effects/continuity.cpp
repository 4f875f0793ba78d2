// SPH continuity for the 2-D density rho* = Z rho (paper eq. A.15), summed
// over fluid neighbours of the same cell with the neighbour's mass m_j
// (the paper prints m_i; decision D2).
#include "../kernel.hpp"
#include "effects.hpp"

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
    const double h = s.h;
    const int n = p.size();
#pragma omp parallel for schedule(static) if (n > 2000)
    for (int i = 0; i < n; ++i) {
      if (!p.is_fluid(i)) continue;
      double sum = 0;
      for (const int* q = nb.begin(Family::FluidFluid, i); q != nb.end(Family::FluidFluid, i); ++q) {
        const int j = *q;
        const Eigen::Vector2d dx = p.x.col(i) - p.x.col(j);
        const double r = dx.norm();
        if (r >= 2.0 * h) continue;
        sum += p.mass[j] * kernel::dWdr_over_r(r, h) * (p.v.col(i) - p.v.col(j)).dot(dx);
      }
      p.drho2d[i] += sum;
    }
  }
};

}  // namespace
std::unique_ptr<Effect> make_continuity() { return std::make_unique<Continuity>(); }
}  // namespace drycell::effects
