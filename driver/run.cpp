#include "run.hpp"

#include <filesystem>

#include "io/checkpoint.hpp"
#include "io/provenance.hpp"
#include "io/run_folder.hpp"
#include "io/run_writer.hpp"

namespace drycell {
namespace fs = std::filesystem;
namespace {

// The run folder's writers plus the checkpoint policy: a checkpoint holds
// the sweep's position and what the writers have so far.
class DriverObserver final : public SweepObserver {
 public:
  DriverObserver(const Scene& sc, const RunOptions& opt, RunFolderWriter& folder)
      : sc_(sc), opt_(opt), folder_(folder), path_(opt.out_dir + "/checkpoint.bin"),
        digest_(sc.run.checkpoint_interval > 0 || opt.resume ? scene_digest(sc) : "") {}

  void state_begin(int k, double x, bool resumed) override { folder_.state_begin(k, x, resumed); }
  void sample(const Simulation& sim, const SystemMetrics& m, const EquilibriumReport& eq, double dt) override {
    folder_.sample(sim, m, eq, dt);
  }
  void progress(double x, const Simulation& sim, double distance) override {
    if (opt_.progress) opt_.progress(x, sim.state().step, sim.state().time, distance);
  }
  void snapshot(const Simulation& sim) override { folder_.snapshot(sim); }
  void unstable(const State& good, const Diagnostic& d) override { folder_.unstable(good, d); }
  void state_done(const FinishedState& f) override { folder_.state_done(f); }
  void checkpoint(const SweepPosition& at) override {
    write(at);
    if (opt_.stop_after_checkpoints > 0 && ++written_ == opt_.stop_after_checkpoints) throw SweepInterrupted();
  }
  void write(const SweepPosition& at) const {
    const CheckpointHead head{sc_.name, digest_, program_identity()};
    // At a state's start the running state has no series yet.
    write_checkpoint(path_, head, at, folder_.sweep_csv(), at.at_state_start ? std::string() : folder_.series_csv());
  }
  const std::string& path() const { return path_; }

 private:
  const Scene& sc_;
  const RunOptions& opt_;
  RunFolderWriter& folder_;
  std::string path_, digest_;
  int written_ = 0;
};

}  // namespace

SweepResult run_scene(const Scene& sc, const RunOptions& opt) {
  fs::create_directories(opt.out_dir);
  const RunFolderLock lock(opt.out_dir);  // held until the sweep returns or throws
  // A fresh sweep starts from an empty folder: no earlier state folder, table
  // or checkpoint can be taken for part of this run (docs/case-files.md).
  if (!opt.resume) clear_run_results(opt.out_dir);
  RunFolderWriter folder(sc, opt.out_dir);
  DriverObserver obs(sc, opt, folder);
  State start = scene_start_state(sc);
  SweepResult res;
  if (opt.resume) {
    if (!fs::exists(obs.path())) throw std::runtime_error(obs.path() + ": no checkpoint to resume from");
    SweepCheckpoint ck = read_checkpoint(obs.path(), sc, start);
    folder.resume_from(std::move(ck.sweep_csv), std::move(ck.series_csv));
    res = run_sweep(sweep_plan(sc), State(), &obs, &ck.sweep);
  } else {
    res = run_sweep(sweep_plan(sc), std::move(start), &obs);
  }
  // The sweep is over: nothing is left to resume, unless the case has
  // states below this run's, which a later --resume may go on to.
  if (opt.more_states && res.next)
    obs.write(*res.next);
  else
    fs::remove(obs.path());
  folder.write_summary(res);
  return res;
}

}  // namespace drycell
