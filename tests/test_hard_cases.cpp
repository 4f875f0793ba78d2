// Hard cases stay numerically stable (issue 6): very dry states (X/X0 = 0.1),
// grape (the stiffer wall contraction), 20 % porosity, and the adaptive time
// step at 0.9 of the smallest stability limit. Each must finish without the
// stability guard firing (docs/stability.md lists what it watches). The fault
// injection tests (a NaN, a particle pushed through a wall) are in
// test_stability_guard.cpp.
#include <gtest/gtest.h>

#include <filesystem>

#include "helpers.hpp"
#include "driver/run.hpp"
#include "model/run_state.hpp"

namespace drycell {
namespace {
namespace fs = std::filesystem;
using test::source_path;

// A grape cell (6 a side) dried from the fresh equilibrium to 0.3 and on to
// 0.1, dt at 0.9 of the limit: every state reaches equilibrium, stably.
TEST(HardCases, GrapeCellDriedToATenth) {
  Scene sc = load_scene(source_path("cases/turgor/single_cell/grape_x03_turgor_coarse.toml"));
  sc.states = {1.0, 0.3, 0.1};
  sc.run.dt = 0;  // adaptive
  sc.run.dt_factor = 0.9;
  const fs::path dir = test::fresh_temp_dir("drycell_hard_cell");
  const SweepResult res = test::run_scene_in(sc, dir);
  ASSERT_EQ(res.states.size(), 3u);
  double A_prev = 1.01;
  for (const auto& st : res.states) {
    EXPECT_FALSE(st.result.diag.unstable) << st.result.diag.message;
    EXPECT_TRUE(st.result.equilibrium) << "X/X0 " << st.result.x_nominal << ": " << st.result.stop_reason;
    EXPECT_LT(st.all.A, A_prev) << "A/A0 must fall as the cell dries";
    A_prev = st.all.A;
    RecordProperty("A_over_A0_at_" + std::to_string(st.result.x_nominal).substr(0, 4), test::sci(st.all.A));
  }
  fs::remove_all(dir);
}

// The remedy of mechanism 6 (docs/stability.md), shown: with the wall-spring
// limits taken one at a time ("separate") the same cell at 0.9 of the limit
// blows up in the drying ramp and the guard reports it; combined it is stable.
TEST(HardCases, SeparateSpringLimitsBlowUpCombinedDoNot) {
  Scene sc = load_scene(source_path("cases/turgor/single_cell/grape_x03_turgor_coarse.toml"));
  sc.states = {1.0, 0.3};
  sc.run.dt = 0;
  sc.run.dt_factor = 0.9;
  const fs::path dir = test::fresh_temp_dir("drycell_hard_springs");
  for (bool combined : {false, true}) {
    sc.run.combine_wall_springs = combined;
    const SweepResult res = test::run_scene_in(sc, dir);
    ASSERT_EQ(res.states.size(), 2u);
    const auto& dried = res.states[1].result;
    if (combined) {
      EXPECT_FALSE(dried.diag.unstable) << dried.diag.message;
      EXPECT_TRUE(dried.equilibrium) << dried.stop_reason;
    } else {
      EXPECT_TRUE(dried.diag.unstable) << "separate limits were expected to fail here: " << dried.stop_reason;
      RecordProperty("separate_limits_failure", dried.diag.message);
    }
  }
  fs::remove_all(dir);
}

// The remedy of mechanism 2, shown: prescribed-moisture drying (no osmosis in
// the dried state) of an apple cell at the fixed 5e-9 s blows up within a few
// thousand steps with the continuity equation on v_{n-1/2} ("lagged"), and
// reaches equilibrium with v_{n+1/2} ("half_step", decision D24).
TEST(HardCases, PrescribedMoistureNeedsTheHalfStepDensity) {
  Scene sc = load_scene(source_path("cases/turgor/single_cell/apple_x03_turgor_coarse.toml"));
  // Per-particle osmosis damps the lagged mode in the fresh inflation (the
  // test below), so the failure shown here is the dried state's own.
  sc.material.osmosis_pressure = Material::OsmosisPressure::Particle;
  sc.states = {1.0, 0.8};
  sc.drying.reading = DryingReading::PrescribedMoisture;
  std::erase(sc.effects_dried, std::string("osmotic_mass_transfer"));
  sc.effects_dried.push_back("moisture_removal");
  const fs::path dir = test::fresh_temp_dir("drycell_hard_prescribed");
  for (bool half_step : {false, true}) {
    sc.run.half_step_density = half_step;
    const SweepResult res = test::run_scene_in(sc, dir);
    ASSERT_EQ(res.states.size(), 2u);
    EXPECT_TRUE(res.states[0].result.equilibrium) << res.states[0].result.stop_reason;
    const auto& dried = res.states[1];
    if (half_step) {
      EXPECT_FALSE(dried.result.diag.unstable) << dried.result.diag.message;
      EXPECT_TRUE(dried.result.equilibrium) << dried.result.stop_reason;
      EXPECT_NEAR(dried.all.x_measured, 0.8, 1e-3);  // the moisture the reading prescribes
      RecordProperty("A_over_A0_at_0.8", test::sci(dried.all.A));
    } else {
      EXPECT_TRUE(dried.result.diag.unstable) << "the lagged density was expected to fail here: "
                                              << dried.result.stop_reason;
      RecordProperty("lagged_failure", dried.result.diag.message);
    }
  }
  fs::remove_all(dir);
}

// Why every library case runs the half-step density (2026-12-22): with the
// library's equal-mass osmosis ("bulk_mean", D25) nothing damps the lagged
// update's density mode any more, and the fresh apple cell inflating under
// it runs away within some 1,000 steps; with the half step it reaches
// turgor equilibrium.
TEST(HardCases, EqualMassOsmosisNeedsTheHalfStepDensity) {
  Scene sc = load_scene(source_path("cases/turgor/single_cell/apple_fresh_turgor_coarse.toml"));
  ASSERT_EQ(sc.material.osmosis_pressure, Material::OsmosisPressure::BulkMean);
  const fs::path dir = test::fresh_temp_dir("drycell_hard_equal_mass");
  for (bool half_step : {false, true}) {
    sc.run.half_step_density = half_step;
    const SweepResult res = test::run_scene_in(sc, dir);
    ASSERT_EQ(res.states.size(), 1u);
    const auto& fresh = res.states[0].result;
    if (half_step) {
      EXPECT_FALSE(fresh.diag.unstable) << fresh.diag.message;
      EXPECT_TRUE(fresh.equilibrium) << fresh.stop_reason;
    } else {
      EXPECT_TRUE(fresh.diag.unstable) << "the lagged density was expected to fail here: " << fresh.stop_reason;
      RecordProperty("lagged_steps", std::to_string(fresh.steps));
      EXPECT_LT(fresh.steps, 2000);  // 985 when measured (2026-12-24)
    }
  }
  fs::remove_all(dir);
}

// The grape 20 % porous tissue (39 slots, 7 pores, 6 a side), dt at 0.9 of
// the limit, driven hard: a short fresh inflation (not to equilibrium), then
// one 2e-5 s ramp straight down to X/X0 = 0.1 (the wall contraction and the
// wall mass loss arrive at once) and 3e-5 s of relaxation. The guard checks
// every 100 steps; it must never fire.
TEST(HardCases, GrapePorousTissueDrivenToATenth) {
  Scene sc = load_scene(source_path("cases/turgor/tissue/grape_porous20_turgor_quick.toml"));
  RunControl rc = sc.run;
  rc.dt = 0;
  rc.dt_factor = 0.9;
  State s = scene_start_state(sc);
  auto run = [&](State st, double from, double to, double time, const std::vector<std::string>& effects) {
    Simulation sim(std::move(st), effects);
    RunControl r = rc;
    r.max_time = time;
    DryingControl dry = sc.drying;
    if (to >= 1.0) dry.ramp_time = 0;
    const StateResult res = run_state(sim, from, to, dry, r, nullptr);
    EXPECT_FALSE(res.diag.unstable) << "X/X0 " << to << ": " << res.diag.message;
    EXPECT_NE(res.stop_reason, "unstable");
    RecordProperty("steps_to_" + std::to_string(to).substr(0, 4), std::to_string(res.steps));
    return std::pair<State, StateResult>(std::move(sim.state()), res);
  };
  auto [fresh, r1] = run(std::move(s), 1.0, 1.0, 5e-5, sc.effects_fresh);
  record_fresh_reference(fresh);
  auto [dry1, r01] = run(std::move(fresh), 1.0, 0.1, 5e-5, sc.effects_dried);
  // It did dry: the mean cell area fell well below the fresh one.
  double A1 = 0, A01 = 0;
  for (const auto& c : r1.final.cells) A1 += c.shape.A;
  for (const auto& c : r01.final.cells) A01 += c.shape.A;
  EXPECT_LT(A01 / A1, 0.8);
  RecordProperty("A_ratio_0.1_over_fresh_run", test::sci(A01 / A1));
}

}  // namespace
}  // namespace drycell
