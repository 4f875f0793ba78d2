#include "effect_power.hpp"

#include <algorithm>

namespace drycell {

EffectPower effect_power(const Simulation& sim, const std::vector<std::string>& effects, double dt) {
  Simulation copy(sim.state(), effects);
  copy.half_step_density(sim.half_step_density());
  EffectPower out;
  out.cells = static_cast<int>(copy.state().cells.size());
  for (const auto& e : copy.effects())
    if (e->stage() == Stage::Rates) out.effects.emplace_back(e->name());
  out.fluid.assign(out.effects.size() * out.cells, 0.0);
  out.wall.assign(out.effects.size() * out.cells, 0.0);
  // The accumulators after each effect, less those before it: its own force.
  Eigen::Matrix2Xd before = Eigen::Matrix2Xd::Zero(2, copy.state().p.size());
  copy.compute_rates(dt, [&](const Effect& e, const State& s) {
    if (e.stage() != Stage::Rates) return;
    // By name, not by count: with the half-step density the velocity rates
    // (continuity, which exerts no force) are not run here, and a counter
    // would file every later effect's power under its predecessor's name.
    const size_t e_index = std::find(out.effects.begin(), out.effects.end(), e.name()) - out.effects.begin();
    if (e_index == out.effects.size()) return;  // not a listed rate effect (cannot happen: the list is the copy's)
    for (int k = 0; k < out.cells; ++k) {
      const Cell& c = s.cells[k];
      double pf = 0, pw = 0;
      for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i)
        pf += (s.p.f.col(i) - before.col(i)).dot(s.p.v.col(i));
      for (int i = c.wall_begin; i < c.wall_begin + c.wall_count; ++i)
        pw += (s.p.f.col(i) - before.col(i)).dot(s.p.v.col(i));
      out.fluid[e_index * out.cells + k] = pf;
      out.wall[e_index * out.cells + k] = pw;
    }
    before = s.p.f;
  });
  return out;
}

}  // namespace drycell
