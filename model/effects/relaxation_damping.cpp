// Relaxation damping (dynamic relaxation): a drag F = -m v / tau on every
// particle. Not in the paper. Each dryness state is quasi-static and run to
// rest, and at rest this force is zero, so equilibria are unchanged; it only
// removes the lightly damped collective modes that otherwise take most of the
// run to die out (decision D13; test RelaxationDamping.SameEquilibrium).
#include "effects.hpp"
#include "../omp_defs.hpp"

namespace drycell::effects {
namespace {

class RelaxationDamping final : public Effect {
 public:
  std::string_view name() const override { return "relaxation_damping"; }
  void apply(State& s, const Neighbours&, double) override {
    const double k = 1.0 / s.c.relaxation_time;
    const int n = s.p.size();
#pragma omp parallel for schedule(static) if (n > kOmpParticlesLight)
    for (int i = 0; i < n; ++i) s.p.f.col(i) -= k * s.p.mass[i] * s.p.v.col(i);
  }
  // Explicit drag is stable for dt < 2 tau; keep well inside.
  double dt_limit(const State& s) const override { return 0.5 * s.c.relaxation_time; }
};

}  // namespace
std::unique_ptr<Effect> make_relaxation_damping() { return std::make_unique<RelaxationDamping>(); }
}  // namespace drycell::effects
