// Smoothing length follows the mean cell size (paper eq. A.12):
// h = (D/D0) h0, D the mean equivalent diameter now and D0 its value for the
// set-up hexagons, so about 20 neighbours stay in the support as cells shrink.
#include <cmath>
#include <numbers>

#include "effects.hpp"

namespace drycell::effects {
namespace {

class SmoothingLength final : public Effect {
 public:
  std::string_view name() const override { return "smoothing_length"; }
  Stage stage() const override { return Stage::Geometry; }
  void apply(State& s, const Neighbours&, double) override {
    double D = 0;
    for (const Cell& c : s.cells) D += std::sqrt(4.0 * c.area / std::numbers::pi);
    D /= static_cast<double>(s.cells.size());
    s.h = D / s.D_setup * s.c.h0;
  }
};

}  // namespace
std::unique_ptr<Effect> make_smoothing_length() { return std::make_unique<SmoothingLength>(); }
}  // namespace drycell::effects
