#pragma once
// Runs one dryness state to equilibrium (or a stop), calling an observer for
// samples and snapshots. Nothing here prints or writes files.
#include <string>

#include "drying.hpp"
#include "measure.hpp"
#include "monitors.hpp"
#include "simulation.hpp"

namespace drycell {

struct RunControl {
  double dt = 2e-9;           // fixed step (s); <= 0 selects the adaptive step
  double dt_factor = 0.5;     // adaptive: this fraction of the smallest stability limit
  long max_steps = 1000000;
  double max_time = 1.0;      // s of simulated time in one state
  long check_interval = 100;  // steps between stability and equilibrium checks
  long sample_interval = 1000;    // steps between time-series rows
  long snapshot_interval = 0;     // steps between snapshots (0: final only)
  EquilibriumCriteria eq;
  StabilityLimits stab;
};

struct StateResult {
  double x_nominal = 1;
  long steps = 0;
  double sim_time = 0;
  double wall_time = 0;
  bool equilibrium = false;
  std::string stop_reason;  // equilibrium | max_steps | max_time | unstable
  Diagnostic diag;
  SystemMetrics final;
  EquilibriumReport eq;
  double dt_min = 0, dt_max = 0;
  std::string dt_limiter;   // effect setting the stability limit at the end
  double dt_limit = 0;      // that limit (s)
  double mass_balance = 0;  // (M_end - M_start - transferred) / M_end: round-off only if no mass is lost
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void sample(const Simulation&, const SystemMetrics&, const EquilibriumReport&, double /*dt*/) {}
  virtual void snapshot(const Simulation&) {}
  virtual void progress(const Simulation&, double /*distance*/) {}
  // The state at the last check that passed, when a guard fires.
  virtual void unstable(const State& /*last_good*/, const Diagnostic&) {}
};

StateResult run_state(Simulation& sim, double x_from, double x_to, const DryingControl& dry,
                      const RunControl& rc, RunObserver* obs);

}  // namespace drycell
