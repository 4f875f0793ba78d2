#include "probe.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "model/effect_power.hpp"
#include "model/sweep.hpp"

namespace drycell {
namespace {

// Every sample: one row per cell with its kinetic energy, area, pressure
// residual, cell-cell contacts and the power of every effect.
class ProbeObserver final : public RunObserver {
 public:
  explicit ProbeObserver(const std::vector<std::string>& effects) : effects_(effects) { rows_ << std::setprecision(9); }

  void sample(const Simulation& sim, const SystemMetrics& m, const EquilibriumReport& eq, double dt) override {
    const EffectPower pw = effect_power(sim, effects_, dt);
    if (head_.empty()) header(pw);
    const State& s = sim.state();
    const Neighbours& nb = sim.neighbours();
    const double r02 = s.c.r0_cc * s.c.r0_cc;
    for (int k = 0; k < pw.cells; ++k) {
      const Cell& c = s.cells[k];
      double kf = 0, kw = 0;
      for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) kf += 0.5 * s.p.mass[i] * s.p.v.col(i).squaredNorm();
      int contacts = 0;  // wall pairs with another cell closer than the LJ gap (pushing)
      for (int i = c.wall_begin; i < c.wall_begin + c.wall_count; ++i) {
        kw += 0.5 * s.p.mass[i] * s.p.v.col(i).squaredNorm();
        if (!nb.has(Family::CellCell)) continue;
        for (const int* j = nb.begin(Family::CellCell, i); j != nb.end(Family::CellCell, i); ++j)
          if ((s.p.x.col(i) - s.p.x.col(*j)).squaredNorm() < r02) ++contacts;
      }
      const double Pi = c.Pi;
      const double residual = Pi != 0 ? (m.cells[k].pressure + Pi) / std::abs(Pi) : 0.0;
      rows_ << s.step << "," << s.time << "," << k << "," << (c.on_boundary ? 1 : 0) << "," << kf << "," << kw << ","
            << m.cells[k].shape.A << "," << residual << "," << contacts << "," << eq.distance << "," << eq.area_cell;
      for (size_t e = 0; e < pw.effects.size(); ++e) rows_ << "," << pw.fluid_at(e, k) << "," << pw.wall_at(e, k);
      rows_ << "\n";
      ++count_;
    }
  }
  std::string csv() const { return head_ + rows_.str(); }
  long rows() const { return count_; }

 private:
  void header(const EffectPower& pw) {
    head_ = "step,time_s,cell,on_boundary,ke_fluid_J,ke_wall_J,area_m2,pressure_residual,contacts,eq_distance,eq_area_cell";
    for (const auto& e : pw.effects) head_ += "," + e + "_fluid_W," + e + "_wall_W";
    head_ += "\n";
  }
  const std::vector<std::string>& effects_;
  std::string head_;
  std::ostringstream rows_;
  long count_ = 0;
};

}  // namespace

ProbeResult probe_checkpoint(const Scene& sc, const ProbeOptions& opt) {
  if (opt.every <= 0 || opt.every % sc.run.check_interval != 0)
    throw std::runtime_error(sc.case_file + ": --every " + std::to_string(opt.every) +
                             ": must be a positive multiple of [run] check_interval (" +
                             std::to_string(sc.run.check_interval) + ")");
  if (opt.steps <= 0) throw std::runtime_error("--steps must be positive");
  SweepCheckpoint ck = read_checkpoint(opt.run_dir + "/checkpoint.bin", sc, scene_start_state(sc), true);
  SweepPosition& at = ck.sweep;
  // The state's effects and ramp exactly as the sweep chooses them.
  const SweepPlan plan = sweep_plan(sc);
  const double x = plan.states[at.state_index];
  const auto& effects = plan.effects_at(x);
  Simulation sim(std::move(at.state), effects);
  RunControl rc = sc.run;
  rc.checkpoint_interval = 0;
  rc.snapshot_interval = 0;
  rc.sample_interval = opt.every;
  ProbeResult res;
  res.x_over_x0 = x;
  res.first_step = sim.state().step;
  res.checkpoint_revision = ck.revision;
  // A checkpoint at a state's start (a sweep cut short by --lowest-state)
  // has no progress in it: the state runs from its start.
  const RunProgress* progress = at.at_state_start ? nullptr : &at.progress;
  rc.max_steps = (progress ? res.first_step - at.progress.step0 : 0) + opt.steps;
  ProbeObserver obs(effects);
  const StateResult r = run_state(sim, at.x_prev, x, plan.drying_at(x), rc, &obs, progress);
  res.last_step = sim.state().step;
  res.rows = obs.rows();
  res.stop_reason = r.stop_reason + (r.diag.unstable ? " (" + r.diag.message + ")" : "");
  res.unstable = r.diag.unstable;
  atomic_write(opt.csv, obs.csv());
  return res;
}

}  // namespace drycell
