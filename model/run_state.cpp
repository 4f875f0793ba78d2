#include "run_state.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace drycell {
namespace {

// The adaptive ramp's stop: a cell whose fluid stays below the density floor
// however long its water removal waits. Not an instability: the state is
// measured as it is, with the reason.
Diagnostic physical_limit(const State& s, int k, double x_to, const DryingControl& dry) {
  const Cell& c = s.cells[k];
  Diagnostic d;
  d.check = "physical_limit";
  d.step = s.step, d.time = s.time, d.cell = k;
  d.value = cell_density_ratio(s, c);
  const double pressure = cell_mean_pressure(s, c);
  d.message = "physical_limit at step " + std::to_string(s.step) + ", t = " + std::to_string(s.time) + " s, cell " +
              std::to_string(k) + ": water removal waited " + std::to_string(c.wait) + " s at X/X0 = " +
              std::to_string(c.x_over_x0) + " (target " + std::to_string(x_to) + "), its fluid's mean rho/rho0 " +
              std::to_string(d.value) + " below the floor " + std::to_string(dry.density_floor) + " (" +
              std::to_string(c.wait_density_start) + " when the wait began; lowest " +
              std::to_string(cell_lowest_density_ratio(s, c)) + ", mean pressure " + std::to_string(pressure) +
              " Pa): the wall does not close around less fluid within the wait limit";
  return d;
}

}  // namespace

StateResult run_state(Simulation& sim, double x_from, double x_to, const DryingControl& dry,
                      const RunControl& rc, RunObserver* obs, const RunProgress* resume) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  State& s = sim.state();
  StateResult res;
  res.x_nominal = x_to;
  EquilibriumDetector eq(rc.eq, sim.has("osmotic_mass_transfer"));
  sim.combine_wall_springs(rc.combine_wall_springs);
  sim.half_step_density(rc.half_step_density);
  RunProgress pg;
  if (resume) {
    pg = *resume;
    eq.load(pg.detector);
  } else {
    pg.start = s.time;
    pg.step0 = s.step;
    for (int i = 0; i < s.p.size(); ++i)
      if (s.p.is_fluid(i)) pg.M_start += s.p.mass[i];
    pg.moved_start = s.mass_transferred;
    pg.dt = rc.dt > 0 ? rc.dt : rc.dt_factor * sim.stable_dt();
    pg.dt_first = pg.dt_min = pg.dt_max = pg.dt;
  }
  const double start = pg.start;
  const long step0 = pg.step0;
  double& dt = pg.dt;
  EquilibriumReport rep;
  State last_good = s;  // copied at every passing check (same sizes: no reallocation)
  bool just_resumed = resume != nullptr;
  // A step that rebuilt the neighbour lists is followed by the guard (only
  // the read-only stability check, so healthy runs are unchanged): a state
  // blowing up between checks moves far and rebuilds often, and its lists
  // grow towards n^2 pairs, so the next regular check may be hours away.
  bool guard_now = false;
  auto stop_unstable = [&](const Diagnostic& d) {
    res.diag = d;
    res.stop_reason = "unstable";
    if (obs) obs->unstable(last_good, d);
  };
  // The order within one pass is what bit-for-bit resume depends on: a
  // checkpoint is taken first, at the top of a step, before apply_dryness,
  // the checks and the step. A resumed run (just_resumed) enters the loop at
  // that same point with the State, dt and detector of the checkpoint, so it
  // does next exactly what the uninterrupted run did next; a checkpoint taken
  // anywhere later would repeat or skip part of a pass. Sampling is read-only,
  // so a resumed time series goes on where the saved one stopped.
  for (;;) {
    const long n = s.step - step0;
    if (obs && rc.checkpoint_interval > 0 && n > 0 && n % rc.checkpoint_interval == 0 && !just_resumed) {
      pg.detector = eq.save();
      RunProgress now = pg;
      now.wall_before += std::chrono::duration<double>(clock::now() - t0).count();
      obs->checkpoint(sim, now);
    }
    just_resumed = false;
    const double tin = s.time - start;
    if (dry.adaptive()) {
      eq.allow(dryness_reached(s, x_to));
      const auto [cell, wait] = longest_wait(s);
      if (wait > dry.wait_limit) {
        // The state it stops in is measured and written: the guard judges it
        // first (the last regular check may be check_interval - 1 steps old).
        if (const Diagnostic d = check_stability(s, rc.stab); d.unstable) { stop_unstable(d); break; }
        res.diag = physical_limit(s, cell, x_to, dry);
        res.stop_reason = "physical_limit";
        break;
      }
    } else {
      apply_dryness(s, dry, x_from, x_to, tin);
      eq.allow(tin >= dry.ramp_time);
    }
    if (guard_now && n % rc.check_interval != 0) {
      const Diagnostic d = check_stability(s, rc.stab);
      if (d.unstable) { stop_unstable(d); break; }
    }
    if (n % rc.check_interval == 0) {
      Diagnostic d = check_stability(s, rc.stab);
      if (!d.unstable && rc.dt <= 0 && dt < 1e-3 * pg.dt_first) {
        d.unstable = true;
        d.check = "dt_collapse";
        d.step = s.step;
        d.time = s.time;
        d.value = dt;
        d.message = "dt_collapse at step " + std::to_string(s.step) + ": adaptive step " + std::to_string(dt) +
                    " s fell below 1e-3 of its start value";
      }
      if (d.unstable) { stop_unstable(d); break; }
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
        pg.dt_min = std::min(pg.dt_min, dt);
        pg.dt_max = std::max(pg.dt_max, dt);
      }
    }
    if (rc.snapshot_interval > 0 && n > 0 && n % rc.snapshot_interval == 0 && obs) obs->snapshot(sim);
    const long builds = sim.neighbours().builds();
    if (dry.adaptive()) pace_dryness(s, dry, x_from, x_to, dt);  // the rate of this very step
    sim.step(dt);
    if (dry.adaptive()) advance_dryness(s, x_to, dt);
    guard_now = sim.neighbours().builds() != builds;
  }
  res.dt_min = pg.dt_min;
  res.dt_max = pg.dt_max;
  update_cell_geometry(s);
  res.final = measure(s, sim.neighbours(), true);
  res.eq = eq.last();
  res.mass_balance = (res.final.fluid_mass - pg.M_start - (s.mass_transferred - pg.moved_start)) / res.final.fluid_mass;
  res.steps = s.step - step0;
  res.sim_time = s.time - start;
  res.dt_limit = sim.stable_dt(&res.dt_limiter);
  res.wall_time = pg.wall_before + std::chrono::duration<double>(clock::now() - t0).count();
  return res;
}

}  // namespace drycell
