#include "sweep.hpp"

#include <chrono>
#include <cmath>
#include <utility>

#include "geometry.hpp"

namespace drycell {
namespace {

// Porosity and pore / tissue areas against the fresh state (NaN for a single cell).
void tissue_ratios(StateRecord& rec, const SystemMetrics& fresh) {
  const SystemMetrics& m = rec.result.final;
  rec.porosity = m.tissue_area > 0 ? m.porosity : NAN;
  rec.porosity_norm = fresh.porosity > 0 ? m.porosity / fresh.porosity : NAN;
  rec.tissue_area_norm = fresh.tissue_area > 0 ? m.tissue_area / fresh.tissue_area : NAN;
  double a = 0;
  for (size_t k = 0; k < m.pores.size(); ++k) a += m.pores[k].A / fresh.pores[k].A;
  rec.pore_area_norm = m.pores.empty() ? NAN : a / m.pores.size();
}

// The fresh reference measured again from the saved fresh equilibrium: the
// same numbers the uninterrupted sweep measured at the end of that state.
SystemMetrics measure_fresh(const State& fresh_state, const std::vector<std::string>& effects) {
  Simulation sim(fresh_state, effects);
  update_cell_geometry(sim.state());
  return measure(sim.state(), sim.neighbours(), true);
}

// One state's RunObserver: forwards to the sweep's observer and turns a
// checkpoint of the state into a checkpoint of the sweep.
class StateObserver final : public RunObserver {
 public:
  StateObserver(SweepObserver& obs, const SweepPosition& at, double x, long builds_before)
      : obs_(obs), at_(at), x_(x), builds_before_(builds_before) {}
  void sample(const Simulation& sim, const SystemMetrics& m, const EquilibriumReport& eq, double dt) override {
    obs_.sample(sim, m, eq, dt);
  }
  void progress(const Simulation& sim, double distance) override { obs_.progress(x_, sim, distance); }
  void snapshot(const Simulation& sim) override { obs_.snapshot(sim); }
  void unstable(const State& good, const Diagnostic& d) override { obs_.unstable(good, d); }
  void checkpoint(const Simulation& sim, const RunProgress& pg) override {
    SweepPosition p;
    p.state_index = at_.state_index, p.x_prev = at_.x_prev, p.done = at_.done;
    p.have_fresh = at_.have_fresh;
    if (p.have_fresh) p.fresh = at_.fresh;
    p.state = sim.state(), p.progress = pg;
    // The count goes on from the checkpoint it resumed from (if any), as the summary's does.
    p.neighbour_builds = sim.neighbours().builds() + builds_before_;
    obs_.checkpoint(p);
  }

 private:
  SweepObserver& obs_;
  const SweepPosition& at_;
  double x_;
  long builds_before_;
};

}  // namespace

StateBrief brief_of(const StateRecord& r) {
  StateBrief b;
  b.x_nominal = r.result.x_nominal, b.x_measured = r.all.x_measured, b.A = r.all.A, b.P = r.all.P;
  b.steps = r.result.steps, b.sim_time = r.result.sim_time, b.wall_time = r.result.wall_time;
  b.equilibrium = r.result.equilibrium, b.unstable = r.result.diag.unstable;
  b.stop_reason = r.result.stop_reason, b.diagnostic = r.result.diag.message;
  return b;
}

StateRecord record_of(const StateBrief& b) {
  StateRecord r;
  r.result.x_nominal = b.x_nominal, r.all.x_measured = b.x_measured, r.all.A = b.A, r.all.P = b.P;
  r.result.steps = b.steps, r.result.sim_time = b.sim_time, r.result.wall_time = b.wall_time;
  r.result.equilibrium = b.equilibrium, r.result.diag.unstable = b.unstable;
  r.result.stop_reason = b.stop_reason, r.result.diag.message = b.diagnostic;
  return r;
}

SweepResult run_sweep(const SweepPlan& plan, State start, SweepObserver* obs, SweepPosition* resume) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepObserver quiet;
  SweepObserver& o = obs ? *obs : quiet;
  SweepResult out;
  // What a checkpoint of the sweep holds besides the running state; `at.state`
  // is only used to hand the State over between states.
  SweepPosition at;
  at.state = std::move(start);
  SystemMetrics fresh;  // the reference's measurements
  size_t k0 = 0;
  if (resume) {
    at.x_prev = resume->x_prev;
    at.done = resume->done;
    for (const auto& b : at.done) {
      out.states.push_back(record_of(b));
      out.all_equilibrium = out.all_equilibrium && b.equilibrium;
    }
    if (resume->have_fresh) {
      at.fresh = resume->fresh;
      at.have_fresh = true;
      fresh = measure_fresh(*at.fresh, plan.effects_fresh);
    }
    at.state = std::move(resume->state);
    k0 = static_cast<size_t>(resume->state_index);
  }
  bool completed = true;
  for (size_t k = k0; k < plan.states.size(); ++k) {
    const double x = plan.states[k];
    const auto& effects = plan.effects_at(x);
    // A checkpoint inside this state (not one at its start, which a sweep
    // cut short by --lowest-state leaves): its progress, builds and series go on.
    const bool resuming = resume && k == k0 && !resume->at_state_start;
    at.state_index = static_cast<int>(k);
    o.state_begin(static_cast<int>(k), x, resuming);
    Simulation sim(std::move(at.state), effects);
    const long builds_before = resuming ? resume->neighbour_builds : 0;
    StateObserver state_obs(o, at, x, builds_before);
    StateRecord rec;
    rec.result = run_state(sim, at.x_prev, x, plan.drying_at(x), plan.run, &state_obs,
                           resuming ? &resume->progress : nullptr);
    // A resumed state counts the builds before the checkpoint too, and the
    // one the resume makes (its lists are rebuilt from the checkpointed
    // positions): at most one more per resume than an uninterrupted run.
    const long builds = sim.neighbours().builds() + builds_before;
    const long entries = sim.neighbours().entries();
    at.state = std::move(sim.state());
    // Order that bit-for-bit resume depends on: the fresh metrics are this
    // state's final measurement, taken before record_fresh_reference changes
    // the reference lengths and masses; the State a checkpoint keeps as
    // `fresh` is the one after it, and a resume measures the metrics again
    // from it (measure_fresh), which gives the same bits.
    if (k == 0) {
      fresh = rec.result.final;
      record_fresh_reference(at.state);
      if (plan.run.checkpoint_interval > 0) at.fresh = std::make_shared<const State>(at.state), at.have_fresh = true;
    }
    rec.all = normalise(rec.result.final, fresh, at.state, false);
    rec.interior = normalise(rec.result.final, fresh, at.state, true);
    rec.mean = mean_shape(rec.result.final);
    tissue_ratios(rec, fresh);
    o.state_done({static_cast<int>(k), rec, at.state, effects, builds, entries, k == 0 ? nullptr : &fresh});
    out.all_equilibrium = out.all_equilibrium && rec.result.equilibrium;
    const bool failed = !rec.result.equilibrium;
    at.done.push_back(brief_of(rec));
    out.states.push_back(std::move(rec));
    if (failed && (plan.stop_on_failure || k == 0)) {  // no fresh reference, no dried states
      completed = false;
      break;
    }
    at.x_prev = x;
    // A state's end is a checkpoint too (the next state's start): a run
    // stopped early in a long state keeps every state it finished, however
    // the states fell between the checkpoint interval's steps.
    if (plan.run.checkpoint_interval > 0 && k + 1 < plan.states.size()) {
      at.state_index = static_cast<int>(k + 1);
      at.progress = RunProgress{};
      at.neighbour_builds = 0;
      at.at_state_start = true;
      o.checkpoint(at);
      at.at_state_start = false;
    }
  }
  // Every state ran: where a sweep of more states would go on (the state
  // after the last one, from its end), if the fresh reference was kept.
  if (completed && at.have_fresh) {
    at.state_index = static_cast<int>(plan.states.size());
    at.progress = RunProgress{};
    at.neighbour_builds = 0;
    at.at_state_start = true;
    out.next = std::move(at);
  }
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace drycell
