// Prescribed-moisture drying (reading (a) of docs/model-decisions.md D10): the fluid
// mass of every particle follows m = m_fresh X(t)/X0 while the dryness ramps,
// at constant particle volume (so the density falls with the mass, as the
// third term of eq. A.14). Osmosis is not listed in such scenes.
#include "effects.hpp"

namespace drycell::effects {
namespace {

class MoistureRemoval final : public Effect {
 public:
  std::string_view name() const override { return "moisture_removal"; }
  void apply(State& s, const Neighbours&, double) override {
    auto& p = s.p;
    for (const Cell& c : s.cells) {
      if (c.dx_dt == 0.0 || c.fluid_mass_fresh.empty()) continue;
      for (int q = 0; q < c.fluid_count; ++q) {
        const int i = c.fluid_begin + q;
        const double dm = c.fluid_mass_fresh[q] * c.dx_dt;
        p.dmass[i] += dm;
        p.drho2d[i] += p.rho2d[i] / p.mass[i] * dm;
      }
    }
  }
};

}  // namespace
std::unique_ptr<Effect> make_moisture_removal() { return std::make_unique<MoistureRemoval>(); }
}  // namespace drycell::effects
