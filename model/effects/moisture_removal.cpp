// Prescribed-moisture drying (reading (a) of docs/model-decisions.md D10): the fluid
// mass of every particle follows m = m_fresh X(t)/X0 while the dryness ramps,
// at constant particle volume (so the density falls with the mass, as the
// third term of eq. A.14). Osmosis is not listed in such scenes.
// With the adaptive ramp (D32) a particle already stretched below the
// density floor keeps its water and the others of its cell lose that much
// more: a particle caught in a wall fold, which no wall compresses, would
// otherwise be drained into tension (-15 MPa at rho/rho0 0.81 in the apple
// dense tissue at X/X0 0.2) until the density guard stops the run. The
// cell's total still follows m_fresh X(t)/X0.
#include "effects.hpp"

namespace drycell::effects {
namespace {

class MoistureRemoval final : public Effect {
 public:
  std::string_view name() const override { return "moisture_removal"; }
  void apply(State& s, const Neighbours&, double) override {
    auto& p = s.p;
    const double floor = s.c.removal_density_floor * s.mat.rho0;
    for (const Cell& c : s.cells) {
      if (c.dx_dt == 0.0 || c.fluid_mass_fresh.empty()) continue;
      double share = 1.0;  // the spared particles' water, taken from the others
      if (floor > 0) {
        double all = 0, losing = 0;
        for (int q = 0; q < c.fluid_count; ++q) {
          all += c.fluid_mass_fresh[q];
          if (p.rho[c.fluid_begin + q] >= floor) losing += c.fluid_mass_fresh[q];
        }
        share = losing > 0 ? all / losing : 0.0;
      }
      for (int q = 0; q < c.fluid_count; ++q) {
        const int i = c.fluid_begin + q;
        if (floor > 0 && p.rho[i] < floor) continue;
        const double dm = c.fluid_mass_fresh[q] * c.dx_dt * share;
        p.dmass[i] += dm;
        p.drho2d[i] += p.rho2d[i] / p.mass[i] * dm;
      }
    }
  }
};

}  // namespace
std::unique_ptr<Effect> make_moisture_removal() { return std::make_unique<MoistureRemoval>(); }
}  // namespace drycell::effects
