#pragma once
// Runs one dryness state to equilibrium (or a stop), calling an observer for
// samples and snapshots. Nothing here prints or writes files.
#include <string>
#include <vector>

#include "drying.hpp"
#include "measure.hpp"
#include "monitors.hpp"
#include "simulation.hpp"

namespace drycell {

struct RunControl {
  double dt = 2e-9;           // fixed step (s); <= 0 selects the adaptive step
  double dt_factor = 0.5;     // adaptive: this fraction of the smallest stability limit
  bool combine_wall_springs = true;  // wall-spring limits add as omega^2 (false: plain minimum)
  bool half_step_density = false;    // continuity with v_{n+1/2} ([run] density_update, D24)
  long max_steps = 1000000;
  double max_time = 1.0;      // s of simulated time in one state
  long check_interval = 100;  // steps between stability and equilibrium checks
  long sample_interval = 1000;    // steps between time-series rows
  long snapshot_interval = 0;     // steps between snapshots (0: final only)
  long checkpoint_interval = 0;   // steps between checkpoints (0: none)
  EquilibriumCriteria eq;
  StabilityLimits stab;
};

struct StateResult {
  double x_nominal = 1;
  long steps = 0;
  double sim_time = 0;
  double wall_time = 0;
  bool equilibrium = false;
  std::string stop_reason;  // equilibrium | max_steps | max_time | unstable | physical_limit (adaptive ramp)
  Diagnostic diag;
  SystemMetrics final;
  EquilibriumReport eq;
  double dt_min = 0, dt_max = 0;
  std::string dt_limiter;   // effect setting the stability limit at the end
  double dt_limit = 0;      // that limit (s)
  double mass_balance = 0;  // (M_end - M_start - transferred) / M_end: round-off only if no mass is lost
};

// What run_state carries from step to step besides the State itself: with
// the State it is a checkpoint, and a run resumed from it continues exactly
// as the uninterrupted run would have.
struct RunProgress {
  double start = 0;        // simulated time at the start of this state
  long step0 = 0;          // step count at the start of this state
  double M_start = 0;      // fluid mass at the start (mass balance)
  double moved_start = 0;  // State::mass_transferred at the start
  double dt = 0, dt_first = 0, dt_min = 0, dt_max = 0;
  double wall_before = 0;  // wall-clock seconds spent on this state before the last resume
  std::vector<double> detector;  // EquilibriumDetector::save()
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void sample(const Simulation&, const SystemMetrics&, const EquilibriumReport&, double /*dt*/) {}
  virtual void snapshot(const Simulation&) {}
  virtual void progress(const Simulation&, double /*distance*/) {}
  // The state at the last check that passed, when a guard fires.
  virtual void unstable(const State& /*last_good*/, const Diagnostic&) {}
  // Every RunControl::checkpoint_interval steps, at the top of a step.
  virtual void checkpoint(const Simulation&, const RunProgress&) {}
};

// `resume`: continue from a checkpoint of this state (sim holds its State).
StateResult run_state(Simulation& sim, double x_from, double x_to, const DryingControl& dry,
                      const RunControl& rc, RunObserver* obs, const RunProgress* resume = nullptr);

}  // namespace drycell
