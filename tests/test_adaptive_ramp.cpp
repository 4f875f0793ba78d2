// [drying] ramp = "adaptive" (decision D32): a cell's water leaves at the
// fixed ramp's pace only while its fluid's mean density is above the floor,
// the ramp lands on the named X/X0 exactly, and a cell whose fluid never
// gets back to the floor stops the state as a physical limit, with the
// numbers, not as an instability and not as a silent result.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "model/registry.hpp"
#include "model/run_state.hpp"
#include "model/sweep.hpp"

using namespace drycell;
using namespace drycell::test;
namespace fs = std::filesystem;

namespace {

DryingControl adaptive_ramp(double ramp_time, double floor, double wait_limit) {
  DryingControl d;
  d.reading = DryingReading::PrescribedMoisture;
  d.ramp_time = ramp_time;
  d.density_floor = floor;
  d.wait_limit = wait_limit;
  return d;
}

void set_density(State& s, double ratio) {
  for (const Cell& c : s.cells)
    for (int q = 0; q < c.fluid_count; ++q) s.p.rho[c.fluid_begin + q] = ratio * s.mat.rho0;
}

// The apple coarse cell of the hard cases, under prescribed moisture.
Scene prescribed_cell(bool adaptive) {
  Scene sc = load_scene(source_path("cases/turgor/single_cell/apple_x03_turgor_coarse.toml"));
  sc.states = {1.0, 0.8};
  sc.drying.reading = DryingReading::PrescribedMoisture;
  std::erase(sc.effects_dried, std::string("osmotic_mass_transfer"));
  sc.effects_dried.push_back("moisture_removal");
  sc.run.half_step_density = true;
  if (adaptive) sc.drying.density_floor = 0.95, sc.drying.wait_limit = 10 * sc.drying.ramp_time;
  return sc;
}

}  // namespace

TEST(AdaptiveRamp, FixedRampIsTheDefault) {
  const Scene sc = load_scene(source_path("cases/turgor/single_cell/apple_x03_turgor_coarse.toml"));
  EXPECT_FALSE(sc.drying.adaptive());
}

// One step at a time: below the floor the cell waits and counts the wait;
// back above it, it moves at the fixed ramp's rate and its wait is cleared;
// the last step lands on the target exactly.
TEST(AdaptiveRamp, PausesBelowTheFloorAndLandsOnTheTarget) {
  State s = make_state(apple(), 4);
  record_fresh_reference(s);
  const DryingControl d = adaptive_ramp(1e-5, 0.95, 1e-4);
  const double dt = 1e-7, rate = (0.8 - 1.0) / 1e-5;
  set_density(s, 0.94);
  pace_dryness(s, d, 1.0, 0.8, dt);
  EXPECT_EQ(s.cells[0].dx_dt, 0.0);
  EXPECT_DOUBLE_EQ(s.cells[0].wait, dt);
  advance_dryness(s, 0.8, dt);
  EXPECT_EQ(s.cells[0].x_over_x0, 1.0);
  set_density(s, 0.96);
  pace_dryness(s, d, 1.0, 0.8, dt);
  EXPECT_DOUBLE_EQ(s.cells[0].dx_dt, rate);
  EXPECT_EQ(s.cells[0].wait, 0.0);
  int steps = 0;
  while (!dryness_reached(s, 0.8) && steps < 1000) {
    pace_dryness(s, d, 1.0, 0.8, dt);
    advance_dryness(s, 0.8, dt);
    ++steps;
  }
  EXPECT_EQ(s.cells[0].x_over_x0, 0.8);  // exactly, not within a step's worth
  EXPECT_NEAR(steps, 100, 1);            // at the fixed ramp's pace: 1e-5 s of 1e-7 s steps
  // The next step runs at the target: no rate, the turgor of X/X0 = 0.8.
  pace_dryness(s, d, 1.0, 0.8, dt);
  EXPECT_EQ(s.cells[0].dx_dt, 0.0);
  EXPECT_NEAR(s.cells[0].P_T, apple().P_T * 0.8, 1e-9 * apple().P_T);
}

// Under the adaptive ramp a particle stretched below the floor keeps its
// water; the others of the cell lose that much more, so the cell's rate is
// still m_fresh dX/dt. Without the floor every particle loses its share.
TEST(AdaptiveRamp, RemovalSparesStretchedParticles) {
  State s = make_state(apple(), 4);
  record_fresh_reference(s);
  Cell& c = s.cells[0];
  c.dx_dt = -2.0;
  const int low = c.fluid_begin + 3;
  double fresh = 0;
  for (double m : c.fluid_mass_fresh) fresh += m;
  auto removal = make_effects({"moisture_removal"});
  Neighbours nb;
  for (double floor : {0.0, 0.95}) {
    s.c.removal_density_floor = floor;
    set_density(s, 1.0);
    s.p.rho[low] = 0.9 * s.mat.rho0;
    s.p.dmass.setZero();
    s.p.drho2d.setZero();
    removal[0]->apply(s, nb, 0.0);
    double rate = 0;
    for (int q = 0; q < c.fluid_count; ++q) rate += s.p.dmass[c.fluid_begin + q];
    EXPECT_NEAR(rate, fresh * c.dx_dt, 1e-12 * fresh) << "floor " << floor;
    if (floor > 0) {
      EXPECT_EQ(s.p.dmass[low], 0.0);
      EXPECT_EQ(s.p.drho2d[low], 0.0);
      EXPECT_LT(s.p.dmass[low + 1], c.fluid_mass_fresh[4] * c.dx_dt);  // a larger share
    } else {
      EXPECT_DOUBLE_EQ(s.p.dmass[low], c.fluid_mass_fresh[3] * c.dx_dt);
    }
  }
}

// The same cell dried to 0.8 both ways: the adaptive ramp ends on the named
// moisture to round-off (the fixed ramp's last step lands within a step of
// it), at equilibrium.
TEST(AdaptiveRamp, DriedStateHoldsTheNamedMoisture) {
  const fs::path dir = fresh_temp_dir("drycell_adaptive_ramp");
  for (bool adaptive : {false, true}) {
    const SweepResult res = run_scene_in(prescribed_cell(adaptive), dir);
    ASSERT_EQ(res.states.size(), 2u);
    const auto& dried = res.states[1];
    ASSERT_TRUE(dried.result.equilibrium) << dried.result.stop_reason << " " << dried.result.diag.message;
    if (adaptive) EXPECT_NEAR(dried.all.x_measured, 0.8, 1e-9);
    else EXPECT_NEAR(dried.all.x_measured, 0.8, 1e-3);
    RecordProperty(adaptive ? "adaptive_x_measured" : "fixed_x_measured", sci(dried.all.x_measured));
  }
  fs::remove_all(dir);
}

// A wall that cannot close: no force acts (continuity and the water removal
// only), so the fluid's density falls with its mass and never comes back.
// The ramp waits at the floor, then stops the state as a physical limit,
// naming the cell, its X/X0 and its density.
// A coarse cell with no force on its wall: water removal and continuity only.
State wall_that_cannot_close() {
  State s = make_state(apple(), 4);
  record_fresh_reference(s);
  return s;
}
const std::vector<std::string> kRemovalOnly = {"continuity", "moisture_removal"};
RunControl fixed_step_control() {
  RunControl rc;
  rc.dt = 1e-8;
  rc.max_steps = 100000;
  return rc;
}

TEST(AdaptiveRamp, AWallThatCannotCloseIsAPhysicalLimit) {
  Simulation sim(wall_that_cannot_close(), kRemovalOnly);
  const StateResult r = run_state(sim, 1.0, 0.6, adaptive_ramp(2e-5, 0.95, 1e-5), fixed_step_control(), nullptr, nullptr);
  EXPECT_FALSE(r.equilibrium);
  EXPECT_EQ(r.stop_reason, "physical_limit");
  EXPECT_FALSE(r.diag.unstable);
  EXPECT_EQ(r.diag.check, "physical_limit");
  EXPECT_LT(r.diag.value, 0.95);
  EXPECT_GT(r.diag.value, 0.94);  // it waited at the floor, it did not drain on
  const double x = sim.state().cells[0].x_over_x0;
  EXPECT_GT(x, 0.9);  // stopped about 5 % of the water in, not at the target
  EXPECT_NE(r.diag.message.find("the wall does not close around less fluid"), std::string::npos) << r.diag.message;
  // How far the wall closed during the wait, measured: here not at all (no
  // force acts; the step that crossed the floor took its last water after it).
  const double began = sim.state().cells[0].wait_density_start;
  EXPECT_LT(began, 0.95);
  EXPECT_GT(began, 0.9495);
  EXPECT_LE(r.diag.value, began);
  EXPECT_NE(r.diag.message.find(std::to_string(began) + " when the wait began"), std::string::npos) << r.diag.message;
  EXPECT_NE(r.diag.message.find("target 0.6"), std::string::npos) << r.diag.message;
  // About wait_limit after the floor was crossed: the floor is crossed after
  // 5 % of 0.4 in 2e-5 s, i.e. 2.5e-6 s in.
  EXPECT_NEAR(r.sim_time, 2.5e-6 + 1e-5, 2e-7);
}

// The state a physical limit stops in is measured and written, so the guard
// judges it first. Nothing moves here (no neighbour rebuilds, so no guard
// between regular checks) and the regular checks are too rare to run after
// step 0: with the density band's floor at 0.96, above the ramp's 0.95 floor
// it waits at, only the check at the stop can see the state leave the band.
TEST(AdaptiveRamp, APhysicalLimitIsGuardedBeforeItIsWritten) {
  const State s = wall_that_cannot_close();
  Simulation sim(s, kRemovalOnly);
  RunControl rc = fixed_step_control();
  rc.check_interval = 1000000;
  rc.stab.rho_low = 0.96;
  const StateResult r = run_state(sim, 1.0, 0.6, adaptive_ramp(2e-5, 0.95, 1e-5), rc, nullptr, nullptr);
  EXPECT_EQ(r.stop_reason, "unstable") << r.diag.message;
  EXPECT_EQ(r.diag.check, "density_band") << r.diag.message;
  // The band at its default (0.8) lets the same state stop as the physical limit.
  rc.stab = StabilityLimits{};
  Simulation again(s, kRemovalOnly);
  EXPECT_EQ(run_state(again, 1.0, 0.6, adaptive_ramp(2e-5, 0.95, 1e-5), rc, nullptr, nullptr).stop_reason,
            "physical_limit");
}
