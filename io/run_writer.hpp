#pragma once
// The run folder's writers (README "Run one case"): a SweepObserver that
// writes, as a sweep goes,
//   OUT/sweep.csv                one row per state, rewritten after every state
//   OUT/state_<X>/summary.json   the state in full
//   OUT/state_<X>/timeseries.csv measurements during the run
//   OUT/state_<X>/cells.csv      final per-cell measurements
//   OUT/state_<X>/final.xyz|vtk  final particles (OVITO | ParaView)
//   OUT/state_<X>/snapshots/     every [run] snapshot_interval steps
// and, at the end, OUT/summary.json. Every file is written whole (temporary
// file, then rename). Checkpoints are the driver's (driver/run.cpp); what
// this writer has so far goes into them (sweep_csv, series_csv).
#include <sstream>
#include <string>

#include "model/sweep.hpp"
#include "scene.hpp"

namespace drycell {

class RunFolderWriter final : public SweepObserver {
 public:
  RunFolderWriter(const Scene& sc, std::string out_dir);
  // A resumed sweep: the sweep.csv text and the running state's time series
  // as the checkpoint saved them.
  void resume_from(std::string sweep_csv, std::string series_csv);

  void state_begin(int k, double x, bool resumed) override;
  void sample(const Simulation&, const SystemMetrics&, const EquilibriumReport&, double dt) override;
  void snapshot(const Simulation&) override;
  void unstable(const State& last_good, const Diagnostic&) override;
  void state_done(const FinishedState&) override;

  // OUT/summary.json: the case and every state in brief.
  void write_summary(const SweepResult& res) const;
  const std::string& sweep_csv() const { return sweep_; }
  std::string series_csv() const { return series_.str(); }

 private:
  const Scene& sc_;
  std::string out_;
  double x_ = 1;
  std::string folder_, tag_;
  std::string sweep_;          // sweep.csv so far
  std::string resumed_series_;
  std::ostringstream series_;  // timeseries.csv of the running state
  std::string last_good_;      // the running state's last good frame, if a guard fired
};

}  // namespace drycell
