#pragma once
// The drying sweep (docs/model-decisions.md D10, D11): the dryness states run
// in order, each a quasi-static run to equilibrium from the previous state's
// equilibrium; the first, X/X0 = 1, is the fresh reference every later state
// is normalised against. run_sweep chooses each state's effect list and ramp,
// applies the stop rule and reports through a SweepObserver; it writes no
// file (the run folder: io/run_writer.hpp; the command: driver/run.hpp).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "normalise.hpp"
#include "run_state.hpp"

namespace drycell {

// The part of a case the protocol reads.
struct SweepPlan {
  std::vector<double> states;              // X/X0: first 1.0, then decreasing
  std::vector<std::string> effects_fresh;  // run at X/X0 = 1
  std::vector<std::string> effects_dried;  // run at X/X0 < 1
  DryingControl drying;
  RunControl run;
  bool stop_on_failure = true;  // a state that fails ends the sweep (the fresh one always does)

  const std::vector<std::string>& effects_at(double x) const { return x >= 1.0 ? effects_fresh : effects_dried; }
  // The fresh state starts from the set-up: it has no earlier state to ramp from.
  DryingControl drying_at(double x) const {
    DryingControl d = drying;
    if (x >= 1.0) d.ramp_time = 0;
    return d;
  }
};

// A finished state, normalised against the fresh reference.
struct StateRecord {
  StateResult result;
  Normalised all, interior;
  MeanShape mean;
  double porosity = 0, porosity_norm = 0, pore_area_norm = 0, tissue_area_norm = 0;
};

// A finished state, as much as the sweep's summary needs (what a checkpoint keeps of it).
struct StateBrief {
  double x_nominal = 1, x_measured = 1, A = 1, P = 1;
  long steps = 0;
  double sim_time = 0, wall_time = 0;
  bool equilibrium = false, unstable = false;
  std::string stop_reason, diagnostic;
};
StateBrief brief_of(const StateRecord& r);
StateRecord record_of(const StateBrief& b);

// Where a sweep stands at a checkpoint. With it a resumed sweep continues
// exactly as the uninterrupted one (the order that needs: model/sweep.cpp).
struct SweepPosition {
  int state_index = 0;            // the state being run (index into SweepPlan::states)
  double x_prev = 1;              // the state it dries from
  std::vector<StateBrief> done;   // the states finished before it
  bool have_fresh = false;        // false only while the fresh state itself runs
  // The fresh equilibrium (reference for normalising); shared, never changed
  // once made, so a checkpoint's position does not copy it.
  std::shared_ptr<const State> fresh;
  State state;                    // the state being run, at the checkpoint
  RunProgress progress;
  long neighbour_builds = 0;      // neighbour-list builds of this state so far
  // At the start of state `state_index`, before its first step (`state` the
  // previous state's end): written at every state's end, and where a sweep
  // cut short by --lowest-state stopped.
  bool at_state_start = false;
};

// A state that just finished, for the observer.
struct FinishedState {
  int index = 0;
  const StateRecord& record;
  const State& state;                       // its final particles and cells
  const std::vector<std::string>& effects;  // the list it ran
  long neighbour_builds = 0;                // over the whole state, resumes included
  long neighbour_entries = 0;               // list entries at its end (what its lists cost)
  const SystemMetrics* fresh = nullptr;     // the reference it was normalised against; null for the fresh state
};

class SweepObserver {
 public:
  virtual ~SweepObserver() = default;
  // State k (X/X0 = x) starts, or continues from a checkpoint (resumed).
  virtual void state_begin(int /*k*/, double /*x*/, bool /*resumed*/) {}
  // As RunObserver, for the state running.
  virtual void sample(const Simulation&, const SystemMetrics&, const EquilibriumReport&, double /*dt*/) {}
  virtual void progress(double /*x*/, const Simulation&, double /*distance*/) {}
  virtual void snapshot(const Simulation&) {}
  virtual void unstable(const State& /*last_good*/, const Diagnostic&) {}
  // Every RunControl::checkpoint_interval steps; may throw to stop the sweep.
  virtual void checkpoint(const SweepPosition&) {}
  virtual void state_done(const FinishedState&) {}
};

struct SweepResult {
  std::vector<StateRecord> states;  // resumed: the states finished before, from their briefs
  bool all_equilibrium = true;
  double wall_time = 0;  // s in run_sweep
  // Every planned state ran and the fresh reference was kept ([run]
  // checkpoint_interval > 0): the position at the start of the state after
  // the last, so a plan with more states continues exactly as one sweep.
  std::optional<SweepPosition> next;
};

// Runs plan.states from `start` (the set-up state), or from `resume` (a
// checkpoint; then `start` is not used).
SweepResult run_sweep(const SweepPlan& plan, State start, SweepObserver* obs, SweepPosition* resume = nullptr);

}  // namespace drycell
