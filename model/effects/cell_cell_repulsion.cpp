// Cell-cell LJ repulsion between wall particles of different cells (paper
// eq. A.22): cells never interpenetrate. r0 is the pectin gap T_p (decision D8).
#include "lj_contact.hpp"

namespace drycell::effects {
namespace {

class CellCellRepulsion final : public Effect {
 public:
  std::string_view name() const override { return "cell_cell_repulsion"; }
  void request(NeighbourRequest& req, const State& s) const override { req.want(Family::CellCell, s.c.r0_cc); }
  LjBand band(const State& s) const { return {s.c.f0_rc, s.c.r0_cc, 0.0, s.c.r0_cc}; }
  void apply(State& s, const Neighbours& nb, double) override { lj_gather(s, nb, {Family::CellCell}, band(s)); }
  std::optional<double> energy(const State& s, const Neighbours& nb) const override {
    return lj_energy(s, nb, Family::CellCell, band(s));
  }
  bool wall_spring() const override { return true; }
  double dt_limit(const State& s) const override { return lj_dt_limit(s.c.f0_rc, s.c.r0_cc, min_wall_mass(s)); }
};

}  // namespace
std::unique_ptr<Effect> make_cell_cell_repulsion() { return std::make_unique<CellCellRepulsion>(); }
}  // namespace drycell::effects
