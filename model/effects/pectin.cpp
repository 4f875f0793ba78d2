// Pectin layer (paper eq. A.21): a linear spring between initially facing wall
// particles of neighbouring cells, F = -k_pectin (r - T_p) along the pair
// (decision D8: central spring on the gap length).
#include <cmath>

#include "effects.hpp"

namespace drycell::effects {
namespace {

class Pectin final : public Effect {
 public:
  std::string_view name() const override { return "pectin"; }
  void apply(State& s, const Neighbours&, double) override {
    // Bonds cross cells, so they are summed serially in a fixed order:
    // deterministic and cheap (a few thousand bonds).
    const double k = s.c.k_pectin;
    for (const PectinBond& b : s.pectin) {
      const Eigen::Vector2d d = s.p.x.col(b.k) - s.p.x.col(b.m);
      const double r = d.norm();
      const Eigen::Vector2d F = -k * (r - b.rest) / r * d;  // on k
      s.p.f.col(b.k) += F;
      s.p.f.col(b.m) -= F;
    }
  }
  std::optional<double> energy(const State& s, const Neighbours&) const override {
    double E = 0;
    for (const PectinBond& b : s.pectin)
      E += 0.5 * s.c.k_pectin * std::pow((s.p.x.col(b.k) - s.p.x.col(b.m)).norm() - b.rest, 2);
    return E;
  }
  bool wall_spring() const override { return true; }
  double dt_limit(const State& s) const override {
    double lim = std::numeric_limits<double>::infinity();
    for (const PectinBond& b : s.pectin) {
      const double minv = 1.0 / s.p.mass[b.k] + 1.0 / s.p.mass[b.m];
      lim = std::min(lim, 1.0 / std::sqrt(s.c.k_pectin * minv));
    }
    return lim;
  }
};

}  // namespace
std::unique_ptr<Effect> make_pectin() { return std::make_unique<Pectin>(); }
}  // namespace drycell::effects
