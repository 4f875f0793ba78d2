// Wall-wall LJ repulsion between non-bonded particles of one cell (ring gap
// >= 2): stops a wrinkling wall from passing through itself.
#include "lj_contact.hpp"

namespace drycell::effects {
namespace {

class WallWallRepulsion final : public Effect {
 public:
  std::string_view name() const override { return "wall_wall_repulsion"; }
  void request(NeighbourRequest& req, const State& s) const override { req.want(Family::WallWall, s.c.r0_ww); }
  LjBand band(const State& s) const { return {s.c.f0_rw, s.c.r0_ww, 0.0, s.c.r0_ww}; }
  void apply(State& s, const Neighbours& nb, double) override { lj_gather(s, nb, {Family::WallWall}, band(s)); }
  std::optional<double> energy(const State& s, const Neighbours& nb) const override {
    return lj_energy(s, nb, Family::WallWall, band(s));
  }
  bool wall_spring() const override { return true; }
  double dt_limit(const State& s) const override { return lj_dt_limit(s.c.f0_rw, s.c.r0_ww, min_wall_mass(s)); }
};

}  // namespace
std::unique_ptr<Effect> make_wall_wall_repulsion() { return std::make_unique<WallWallRepulsion>(); }
}  // namespace drycell::effects
