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
  update_cell_geometry(s);
  return s;
}

}  // namespace drycell
