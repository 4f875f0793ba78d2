// Cell height from wall incompressibility (paper eqs. A.16, A.17):
// Z = alpha(lambda) lambda Z0 with lambda the cell's mean element extension,
// and dZ/dt from successive steps. Without this effect Z stays Z0.
#include "../neo_hookean.hpp"
#include "effects.hpp"

namespace drycell::effects {
namespace {

class CellHeight final : public Effect {
 public:
  std::string_view name() const override { return "cell_height"; }
  Stage stage() const override { return Stage::Geometry; }
  void apply(State& s, const Neighbours&, double dt) override {
    for (Cell& c : s.cells) {
      const double lam = c.lambda_mean;
      const double Z = neo_hookean::alpha(lam) * lam * s.mat.Z0;
      c.Z_prev = c.Z;
      c.Z = Z;
      c.dZdt = dt > 0 ? (c.Z - c.Z_prev) / dt : 0.0;
    }
  }
};

}  // namespace
std::unique_ptr<Effect> make_cell_height() { return std::make_unique<CellHeight>(); }
}  // namespace drycell::effects
