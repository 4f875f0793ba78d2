#include "scene.hpp"

#include "model/measure.hpp"

namespace drycell {

SweepPlan sweep_plan(const Scene& sc) {
  SweepPlan p;
  p.states = sc.states;
  p.effects_fresh = sc.effects_fresh;
  p.effects_dried = sc.effects_dried;
  p.drying = sc.drying;
  p.run = sc.run;
  p.stop_on_failure = sc.stop_on_failure;
  return p;
}

State scene_start_state(const Scene& sc) {
  State s = build_state(sc.material, sc.layout);
  s.c.relaxation_time = sc.relaxation_time;
  s.c.removal_density_floor = sc.drying.density_floor;
  s.c.kernel = sc.kernel;
  if (sc.fast_settle) {
    s.c.viscosity_scale = sc.fast.viscosity_factor;
    s.c.osmosis_scale = sc.fast.osmosis_factor;
    s.c.wall_inertia = sc.fast.wall_inertia;
    // Heavier walls: the stiff wall springs' time-step limits grow as the
    // square root; wall_drying scales from wall_mass_fresh, so it keeps this.
    for (Cell& c : s.cells) {
      c.wall_mass_fresh *= sc.fast.wall_inertia;
      for (int e = 0; e < c.wall_count; ++e) s.p.mass[c.wall_begin + e] *= sc.fast.wall_inertia;
    }
  }
  update_cell_geometry(s);
  return s;
}

}  // namespace drycell
