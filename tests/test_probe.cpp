// Power by effect (model/effect_power.hpp) and `drycell probe`: the split
// gives every effect its own force (for an effect with a potential energy,
// its power summed over cells is -dE/dt along the particle velocities), the
// shares add up to the total f . v of each cell, and the probe runs a
// checkpointed state on without touching the run folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "helpers.hpp"
#include "driver/probe.hpp"
#include "model/effect_power.hpp"

namespace drycell {
namespace {
namespace fs = std::filesystem;

// Eight touching cells (6 a side), dried effects, particles moved and set moving.
Scene mini_dense() {
  Scene sc = load_scene(test::source_path("cases/turgor/tissue/apple_mini_turgor_quick.toml"));
  sc.layout.removed.clear();
  sc.layout.row_counts = {3, 2, 3};
  sc.name = "apple_mini_dense_probe_test";
  return sc;
}

Simulation moving_tissue(const Scene& sc) {
  State s = scene_start_state(sc);
  record_fresh_reference(s);  // the set-up as the fresh reference, and a dried state:
  for (Cell& c : s.cells) c.x_over_x0 = 0.4;  // wall contraction and wall drying act
  test::perturb(s, 2718, 0.1 * s.c.x0, 1e-3);  // enough to bring some fluid inside the wall-fluid gap
  return Simulation(std::move(s), sc.effects_dried);
}

TEST(EffectPower, SharesAddUpToEachCellsTotalPower) {
  const Scene sc = mini_dense();
  Simulation sim = moving_tissue(sc);
  const EffectPower pw = effect_power(sim, sc.effects_dried, 1e-9);
  ASSERT_EQ(pw.cells, 8);
  // The total force, from an ordinary rate evaluation of another copy.
  Simulation total(sim.state(), sc.effects_dried);
  total.compute_rates(1e-9);
  const State& s = total.state();
  for (int k = 0; k < pw.cells; ++k) {
    double want = 0, scale = 0, got = 0;
    for (int i = 0; i < s.p.size(); ++i)
      if (s.p.cell[i] == k) {
        want += s.p.f.col(i).dot(s.p.v.col(i));
        scale += s.p.f.col(i).norm() * s.p.v.col(i).norm();
      }
    for (size_t e = 0; e < pw.effects.size(); ++e) got += pw.fluid_at(e, k) + pw.wall_at(e, k);
    ASSERT_GT(scale, 0.0);
    EXPECT_NEAR(got, want, 1e-12 * scale) << "cell " << k;
  }
  // Only force-stage effects, each once, and the run's own state untouched.
  for (const char* geometry : {"cell_height", "smoothing_length", "wall_drying", "equation_of_state"})
    EXPECT_EQ(std::count(pw.effects.begin(), pw.effects.end(), geometry), 0) << geometry;
  EXPECT_EQ(sim.state().p.f.squaredNorm(), 0.0);
}

// The forces at x_n do not depend on the density update (D24), so each
// effect's share is the same with the half-step density, where continuity is
// not run with the other rates, as with the lagged one: the columns of
// `drycell probe` name the effect that did the work.
TEST(EffectPower, HalfStepDensityFilesEachShareUnderItsEffect) {
  const Scene sc = mini_dense();
  Simulation lagged = moving_tissue(sc);
  Simulation half(lagged.state(), sc.effects_dried);
  half.half_step_density(true);
  const EffectPower a = effect_power(lagged, sc.effects_dried, 1e-9);
  const EffectPower b = effect_power(half, sc.effects_dried, 1e-9);
  ASSERT_EQ(a.effects, b.effects);
  int compared = 0;
  for (size_t e = 0; e < a.effects.size(); ++e)
    for (int k = 0; k < a.cells; ++k) {
      EXPECT_EQ(a.fluid_at(e, k), b.fluid_at(e, k)) << a.effects[e] << " cell " << k;
      EXPECT_EQ(a.wall_at(e, k), b.wall_at(e, k)) << a.effects[e] << " cell " << k;
      compared += a.fluid_at(e, k) != 0 || a.wall_at(e, k) != 0;
    }
  EXPECT_GT(compared, 0);
}

class PowerIsMinusEnergyRate : public ::testing::TestWithParam<std::string> {};

TEST_P(PowerIsMinusEnergyRate, AlongTheVelocities) {
  const std::string name = GetParam();
  Scene sc = mini_dense();
  // The library lists one law for the cell-cell contact (D35); the other one
  // runs in its place, so both laws are tested on the same tissue.
  const std::vector<std::string> contacts = {"cell_cell_repulsion", "cell_cell_repulsion_segment"};
  if (std::find(contacts.begin(), contacts.end(), name) != contacts.end())
    for (const std::string& contact : contacts)
      std::replace(sc.effects_dried.begin(), sc.effects_dried.end(), contact, name);
  // An effect the library lists nowhere (an option) joins the tissue's list.
  if (std::find(sc.effects_dried.begin(), sc.effects_dried.end(), name) == sc.effects_dried.end())
    sc.effects_dried.push_back(name);
  Simulation sim = moving_tissue(sc);
  const EffectPower pw = effect_power(sim, sc.effects_dried, 1e-9);
  const auto at = std::find(pw.effects.begin(), pw.effects.end(), name);
  ASSERT_NE(at, pw.effects.end()) << name;
  const size_t e = at - pw.effects.begin();
  double power = 0, scale = 0;
  for (int k = 0; k < pw.cells; ++k) {
    power += pw.fluid_at(e, k) + pw.wall_at(e, k);
    scale += std::abs(pw.fluid_at(e, k)) + std::abs(pw.wall_at(e, k));
  }
  ASSERT_GT(scale, 0.0) << name << " does no work on this state";
  // dE/dt by central differences along x + tau v (tau * |v| ~ 1e-7 x0).
  sim.compute_rates(1e-9);  // geometry and lists as the split saw them
  State& s = sim.state();
  const Effect* eff = sim.effect(name);
  const double tau = 1e-7 * s.c.x0 / 1e-3;
  const Eigen::Matrix2Xd x = s.p.x;
  s.p.x = x + tau * s.p.v;
  const double Ep = *eff->energy(s, sim.neighbours());
  s.p.x = x - tau * s.p.v;
  const double Em = *eff->energy(s, sim.neighbours());
  s.p.x = x;
  const double rate = (Ep - Em) / (2 * tau);
  EXPECT_NEAR(power, -rate, 1e-5 * scale) << name << ": power " << power << " W, -dE/dt " << -rate << " W";
}

// Every effect with an energy but wall_wall_repulsion, which has no pair in
// range on this tissue (non-bonded walls of one cell stay apart) and so no power.
std::vector<std::string> energy_effects_doing_work() {
  std::vector<std::string> out;
  for (const auto& n : effects_with_energy())
    if (n != "wall_wall_repulsion") out.push_back(n);
  return out;
}

INSTANTIATE_TEST_SUITE_P(EnergyEffects, PowerIsMinusEnergyRate,
                         ::testing::ValuesIn(energy_effects_doing_work()),
                         [](const auto& info) { return std::string(info.param); });

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream o;
  o << f.rdbuf();
  return o.str();
}

// 300 steps sampled every 100 from the checkpoint in `dir`.
ProbeOptions probe_300_steps(const fs::path& dir) {
  ProbeOptions po;
  po.run_dir = dir.string();
  po.steps = 300;
  po.every = 100;
  po.csv = (dir / "probe.csv").string();
  return po;
}

TEST(Probe, RunsOnFromACheckpointAndLeavesItAsItWas) {
  Scene sc = mini_dense();
  sc.states = {1.0};
  sc.run.checkpoint_interval = 500;
  const fs::path dir = test::fresh_temp_dir("drycell_probe_test");
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.stop_after_checkpoints = 2;  // stopped in the fresh state at step 1000
  EXPECT_THROW(run_scene(sc, opt), SweepInterrupted);
  const std::string before = read(dir / "checkpoint.bin");
  ASSERT_FALSE(before.empty());

  ProbeOptions po = probe_300_steps(dir);
  const ProbeResult r = probe_checkpoint(sc, po);
  EXPECT_EQ(r.first_step, 1000);
  EXPECT_EQ(r.last_step, 1300);
  EXPECT_EQ(r.stop_reason, "max_steps");
  EXPECT_FALSE(r.unstable);
  EXPECT_EQ(read(dir / "checkpoint.bin"), before);
  EXPECT_FALSE(fs::exists(dir / "state_1.00"));  // no results of a state written

  std::istringstream csv(read(po.csv));
  std::string head, line;
  std::getline(csv, head);
  EXPECT_NE(head.find("pectin_wall_W"), std::string::npos);
  EXPECT_NE(head.find("cell_cell_repulsion_segment_fluid_W"), std::string::npos);  // the library's contact (D35)
  EXPECT_EQ(head.find("moisture_removal"), std::string::npos);  // not in the scene: no column
  long rows = 0;
  std::set<std::string> steps;
  while (std::getline(csv, line)) {
    ++rows;
    steps.insert(line.substr(0, line.find(',')));
  }
  EXPECT_EQ(rows, r.rows);
  EXPECT_EQ(rows, 8 * static_cast<long>(steps.size()));  // one row per cell per sample
  EXPECT_EQ(steps, (std::set<std::string>{"1000", "1100", "1200", "1300"}));

  // A probe the guard stops says so (ProbeResult.unstable, which `drycell
  // probe` turns into exit 1), so its rows are not read as a healthy state's:
  // here a density band no fluid is inside.
  Scene tight = sc;
  tight.run.stab.rho_low = 0.9999, tight.run.stab.rho_high = 1.0001;
  const ProbeResult bad = probe_checkpoint(tight, po);
  EXPECT_TRUE(bad.unstable);
  EXPECT_NE(bad.stop_reason.find("density_band"), std::string::npos) << bad.stop_reason;

  po.every = 150;  // not a multiple of check_interval (100): no probe at all
  try {
    probe_checkpoint(sc, po);
    ADD_FAILURE() << "an interval off the check grid was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("check_interval"), std::string::npos) << e.what();
  }
}

// A checkpoint at a state's start (a sweep cut short by --lowest-state) has
// no progress: the probe runs that state from its start, not from a zero dt.
TEST(Probe, RunsAStateFromTheCheckpointAtItsStart) {
  Scene sc = mini_dense();
  sc.states = {1.0, 0.8};
  sc.run.checkpoint_interval = 500;
  sc.run.max_steps = 2000;
  sc.run.eq.window = 2e-6, sc.run.eq.windows = 1;
  sc.run.eq.pressure_tol = 1.0, sc.run.eq.mass_tol = 1.0, sc.run.eq.area_tol = 1.0, sc.run.eq.speed_tol = 100.0;
  const fs::path dir = test::fresh_temp_dir("drycell_probe_start_test");
  Scene upper = sc;
  upper.states = {1.0};
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.more_states = true;
  const SweepResult fresh = run_scene(upper, opt);
  ASSERT_TRUE(fs::exists(dir / "checkpoint.bin"));
  const ProbeOptions po = probe_300_steps(dir);
  const ProbeResult r = probe_checkpoint(sc, po);
  EXPECT_EQ(r.x_over_x0, 0.8);
  EXPECT_EQ(r.first_step, fresh.states[0].result.steps);
  EXPECT_EQ(r.last_step, r.first_step + 300);
  EXPECT_EQ(r.stop_reason, "max_steps");
  EXPECT_FALSE(r.unstable);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace drycell
