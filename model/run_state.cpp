#include "run_state.hpp"

#include <chrono>
#include <cmath>

namespace drycell {

StateResult run_state(Simulation& sim, double x_from, double x_to, const DryingControl& dry,
                      const RunControl& rc, RunObserver* obs) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  State& s = sim.state();
  StateResult res;
  res.x_nominal = x_to;
  const double start = s.time;
  const long step0 = s.step;
  EquilibriumDetector eq(rc.eq, sim.has("osmotic_mass_transfer"));
  double M_start = 0;
  for (int i = 0; i < s.p.size(); ++i)
    if (s.p.is_fluid(i)) M_start += s.p.mass[i];
  const double moved_start = s.mass_transferred;
  EquilibriumReport rep;
  double dt = rc.dt > 0 ? rc.dt : rc.dt_factor * sim.stable_dt();
  const double dt_first = dt;
  res.dt_min = res.dt_max = dt;
  State last_good = s;  // copied at every passing check (same sizes: no reallocation)
  for (;;) {
    const double tin = s.time - start;
    apply_dryness(s, dry, x_from, x_to, tin);
    eq.allow(tin >= dry.ramp_time);
    const long n = s.step - step0;
    if (n % rc.check_interval == 0) {
      Diagnostic d = check_stability(s, rc.stab);
      if (!d.unstable && rc.dt <= 0 && dt < 1e-3 * dt_first) {
        d.unstable = true;
        d.check = "dt_collapse";
        d.step = s.step;
        d.time = s.time;
        d.value = dt;
        d.message = "dt_collapse at step " + std::to_string(s.step) + ": adaptive step " + std::to_string(dt) +
                    " s fell below 1e-3 of its start value";
      }
      if (d.unstable) {
        res.diag = d;
        res.stop_reason = "unstable";
        if (obs) obs->unstable(last_good, d);
        break;
      }
      last_good = s;
      const bool sample_now = rc.sample_interval > 0 && n % rc.sample_interval == 0;
      SystemMetrics m = measure(s, sim.neighbours(), sample_now);
      eq.sample(s.time, s, m, rep);
      if (sample_now && obs) obs->sample(sim, m, eq.last(), dt);
      if (obs) obs->progress(sim, eq.last().distance);
      if (eq.reached()) { res.equilibrium = true; res.stop_reason = "equilibrium"; break; }
      if (n >= rc.max_steps) { res.stop_reason = "max_steps"; break; }
      if (tin >= rc.max_time) { res.stop_reason = "max_time"; break; }
      if (rc.dt <= 0) {
        dt = rc.dt_factor * sim.stable_dt();
        res.dt_min = std::min(res.dt_min, dt);
        res.dt_max = std::max(res.dt_max, dt);
      }
    }
    if (rc.snapshot_interval > 0 && n > 0 && n % rc.snapshot_interval == 0 && obs) obs->snapshot(sim);
    sim.step(dt);
  }
  update_cell_geometry(s);
  res.final = measure(s, sim.neighbours(), true);
  res.eq = eq.last();
  res.mass_balance = (res.final.fluid_mass - M_start - (s.mass_transferred - moved_start)) / res.final.fluid_mass;
  res.steps = s.step - step0;
  res.sim_time = s.time - start;
  res.dt_limit = sim.stable_dt(&res.dt_limiter);
  res.wall_time = std::chrono::duration<double>(clock::now() - t0).count();
  return res;
}

}  // namespace drycell
