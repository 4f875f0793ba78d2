// Smoothing length from the fluid's own particle spacing: h = h0/x0 *
// sqrt(mean m/rho*), the 2-D form of the usual h = eta (m/rho)^(1/d). The
// paper evolves h "to maintain approximately 20 particles within the
// influencing domain" and writes that as h = (D/D0) h0 (eq. A.12); the cell
// diameter stops tracking the fluid spacing once the fluid gains mass in the
// fresh inflation (h/spacing 1.2 -> 1.0, ~12 neighbours) or loses it under
// prescribed moisture (docs/model-decisions.md D17). h = h0 at set-up, where
// every particle has m/rho* = x0^2.
#include <cmath>

#include "effects.hpp"

namespace drycell::effects {
namespace {

class SmoothingLengthFluidSpacing final : public Effect {
 public:
  std::string_view name() const override { return "smoothing_length_fluid_spacing"; }
  Stage stage() const override { return Stage::Geometry; }
  void apply(State& s, const Neighbours&, double) override {
    const double v = s.mean_fluid_area();
    if (v > 0) s.h = s.c.h0 / s.c.x0 * std::sqrt(v);
  }
};

}  // namespace
std::unique_ptr<Effect> make_smoothing_length_fluid_spacing() {
  return std::make_unique<SmoothingLengthFluidSpacing>();
}
}  // namespace drycell::effects
