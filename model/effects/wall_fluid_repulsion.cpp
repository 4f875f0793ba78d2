// Wall-fluid LJ repulsion (paper eqs. A.5, A.6, A.19): carries the turgor of
// the fluid to the wall and keeps fluid inside. Acts on both partners.
#include "lj_contact.hpp"

namespace drycell::effects {
namespace {

class WallFluidRepulsion final : public Effect {
 public:
  std::string_view name() const override { return "wall_fluid_repulsion"; }
  void request(NeighbourRequest& req, const State& s) const override {
    req.want(Family::FluidWall, s.c.r0_wf);
    req.want(Family::WallFluid, s.c.r0_wf);
  }
  LjBand band(const State& s) const { return {s.c.f0_rf, s.c.r0_wf, 0.0, s.c.r0_wf}; }
  void apply(State& s, const Neighbours& nb, double) override {
    lj_gather(s, nb, {Family::FluidWall, Family::WallFluid}, band(s));
  }
  std::optional<double> energy(const State& s, const Neighbours& nb) const override {
    return lj_energy(s, nb, Family::FluidWall, band(s));
  }
  bool wall_spring() const override { return true; }
  double dt_limit(const State& s) const override {
    double m = std::numeric_limits<double>::infinity();
    for (int i = 0; i < s.p.size(); ++i) m = std::min(m, s.p.mass[i]);
    return lj_dt_limit(s.c.f0_rf, s.c.r0_wf, m);
  }
};

}  // namespace
std::unique_ptr<Effect> make_wall_fluid_repulsion() { return std::make_unique<WallFluidRepulsion>(); }
}  // namespace drycell::effects
