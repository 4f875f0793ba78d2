// Decisions D4 and D13 shown by runs: the paper's LJ strengths read in SI let
// fluid through the wall, the calibrated ones hold it; relaxation damping
// does not move the equilibrium.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "model/run_state.hpp"

using namespace drycell;
using namespace drycell::test;

namespace {

StateResult run_fresh(Scene sc, double max_time) {
  sc.run.max_time = max_time;
  sc.run.max_steps = 10000000;
  Simulation sim(scene_start_state(sc), sc.effects_fresh);
  return run_state(sim, 1.0, 1.0, sc.drying, sc.run, nullptr);
}

}  // namespace

TEST(LeakageTest, PaperStrengthLeaksCalibratedHolds) {
  Scene sc = load_scene(source_path("cases/turgor/single_cell/apple_fresh_turgor_coarse.toml"));
  ASSERT_DOUBLE_EQ(sc.material.lj_calibration, 100.0);
  // Calibrated: 4e-5 s of inflation (with the paper's values a quarter of the
  // fluid was outside within this time: decision D4), nothing escapes.
  const StateResult held = run_fresh(sc, 4e-5);
  // It ran its whole time (the guard, which checks containment, never fired).
  EXPECT_EQ(held.stop_reason, "max_time") << held.diag.message;
  // The paper's values read in SI.
  sc.material.lj_calibration = 1.0;
  const StateResult leak = run_fresh(sc, 4e-5);
  EXPECT_EQ(leak.stop_reason, "unstable");
  EXPECT_EQ(leak.diag.check, "fluid_escaped") << leak.diag.message;
}

TEST(RelaxationDamping, SameEquilibrium) {
  Scene plain = load_scene(source_path("cases/turgor/single_cell/apple_fresh_turgor_coarse.toml"));
  Scene damped = plain;
  damped.effects_fresh.push_back("relaxation_damping");
  damped.relaxation_time = 1e-5;
  const StateResult a = run_fresh(plain, 2e-3), b = run_fresh(damped, 2e-3);
  ASSERT_TRUE(a.equilibrium) << a.stop_reason;
  ASSERT_TRUE(b.equilibrium) << b.stop_reason;
  const double Aa = a.final.cells[0].shape.A, Ab = b.final.cells[0].shape.A;
  // Both stop when window-mean areas change by < 1e-4 per window; the creep
  // still to come at that rate is a few 1e-4 of the area (creep time ~3e-4 s
  // at 10/s): 1e-3 relative covers it with margin.
  EXPECT_NEAR(Ab / Aa, 1.0, 1e-3) << "A without " << Aa << " with " << Ab;
  EXPECT_NEAR(b.final.cells[0].pressure / a.final.cells[0].pressure, 1.0, 0.01);
}
