// Wall-fluid LJ attraction (paper eq. A.20): keeps the outer fluid against the
// wall as cells shrink. Decision D6: it is the attractive branch of the same
// LJ form, r0 < r <= attraction_range r0, with strength f0_a, switched off
// smoothly towards the cut-off so the force has no jump.
#include "lj_contact.hpp"

namespace drycell::effects {
namespace {

class WallFluidAttraction final : public Effect {
 public:
  std::string_view name() const override { return "wall_fluid_attraction"; }
  void request(NeighbourRequest& req, const State& s) const override {
    req.want(Family::FluidWall, band(s).hi);
    req.want(Family::WallFluid, band(s).hi);
  }
  LjBand band(const State& s) const {
    return {s.c.f0_a, s.c.r0_wf, s.c.r0_wf, s.mat.attraction_range * s.c.r0_wf, true};
  }
  void apply(State& s, const Neighbours& nb, double) override {
    lj_gather(s, nb, {Family::FluidWall, Family::WallFluid}, band(s));
  }
  std::optional<double> energy(const State& s, const Neighbours& nb) const override {
    return lj_energy(s, nb, Family::FluidWall, band(s));
  }
};

}  // namespace
std::unique_ptr<Effect> make_wall_fluid_attraction() { return std::make_unique<WallFluidAttraction>(); }
}  // namespace drycell::effects
