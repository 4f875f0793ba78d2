// Wall drying: the wall particle mass falls in proportion with drying
// (paper section 9.1), m = m_fresh [phi + (1 - phi) X/X0], phi the part of the
// wall mass that does not dry away (material key wall_dry_fraction; 0 is the
// paper's "proportional" reading, decision D9).
#include "effects.hpp"

namespace drycell::effects {
namespace {

class WallDrying final : public Effect {
 public:
  std::string_view name() const override { return "wall_drying"; }
  Stage stage() const override { return Stage::Geometry; }
  void apply(State& s, const Neighbours&, double) override {
    const double phi = s.mat.wall_dry_fraction;
    for (const Cell& c : s.cells) {
      const double m = c.wall_mass_fresh * (phi + (1.0 - phi) * c.x_over_x0);
      // Written only when it changes (ramps): a serial write every step would
      // pull every wall particle's cache line to this core.
      for (int e = 0; e < c.wall_count; ++e)
        if (s.p.mass[c.wall_begin + e] != m) s.p.mass[c.wall_begin + e] = m;
    }
  }
};

}  // namespace
std::unique_ptr<Effect> make_wall_drying() { return std::make_unique<WallDrying>(); }
}  // namespace drycell::effects
