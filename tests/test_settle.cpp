// [run] settle = "fast" (docs/time-to-solution.md) under the model it was
// measured on, per-particle osmosis and the lagged density (D24, D25; the
// library's until 2026-12-22): there it changes the path to each turgid
// equilibrium, not the equilibrium - the same single cell and a small tissue,
// run with both modes, end at the same areas and pressures, and the fast mode
// gets the tissue there in fewer steps (a step count, deterministic). Under
// the library's bulk-mean law it does not (a fresh cell's area moves by
// 1.5e-3, the tissue takes more steps): these tests pin the mode's old model,
// they do not claim it for the library's. The settle factors themselves: the
// physical wall mass is still what is reported, and the dynamics mode is untouched.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "model/sweep.hpp"

using namespace drycell;
using namespace drycell::test;

namespace {

// The model the fast mode's end points were measured on (until 2026-12-22):
// per-particle osmosis (D25) and the lagged density update (D24).
void as_measured(Scene& sc) {
  sc.material.osmosis_pressure = Material::OsmosisPressure::Particle;
  sc.run.half_step_density = false;
}

Scene with_settle(const std::string& case_file, bool fast) {
  Scene sc = load_scene(source_path(case_file));
  sc.fast_settle = fast;
  return sc;
}

SweepResult sweep(const Scene& sc) { return run_sweep(sweep_plan(sc), scene_start_state(sc), nullptr); }

double cell_area(const StateRecord& r) { return r.result.final.cells[0].shape.A; }

}  // namespace

TEST(FastSettle, DynamicsIsTheDefaultAndChangesNothing) {
  const Scene sc = load_scene(source_path("cases/turgor/single_cell/apple_fresh_turgor_coarse.toml"));
  EXPECT_FALSE(sc.fast_settle);
  const State s = scene_start_state(sc);
  EXPECT_EQ(s.c.viscosity_scale, 1.0);
  EXPECT_EQ(s.c.osmosis_scale, 1.0);
  EXPECT_EQ(s.c.wall_inertia, 1.0);
}

TEST(FastSettle, WallInertiaScalesTheMassButNotTheReportedMass) {
  const Scene dyn = with_settle("cases/turgor/single_cell/apple_fresh_turgor_coarse.toml", false);
  Scene fast = dyn;
  fast.fast_settle = true;
  fast.fast.wall_inertia = 4;
  const State a = scene_start_state(dyn), b = scene_start_state(fast);
  const int w = a.cells[0].wall_begin;
  EXPECT_DOUBLE_EQ(b.p.mass[w], 4 * a.p.mass[w]);
  EXPECT_DOUBLE_EQ(b.cells[0].wall_mass_fresh, 4 * a.cells[0].wall_mass_fresh);
  const int f = a.cells[0].fluid_begin;
  EXPECT_EQ(b.p.mass[f], a.p.mass[f]);  // the fluid's mass is its water: never scaled
  Simulation sa(a, dyn.effects_fresh), sb(b, fast.effects_fresh);
  EXPECT_NEAR(measure(sb.state(), sb.neighbours(), false).wall_mass / measure(sa.state(), sa.neighbours(), false).wall_mass,
              1.0, 1e-14);
}

// A turgid single cell: fresh (osmosis inflates it) and dried to 0.6 under
// the turgor-controlled reading. Both equilibria are set by the pressure
// balance, so both modes must find the same one. (No steps claim here: a
// single cell has no relaxation drag, and with the fast mode's lower
// viscosity it rings longer: 180,000 steps against 122,000 at dt 5e-9 s,
// docs/time-to-solution.md.)
TEST(FastSettle, SingleCellReachesTheDynamicsEquilibrium) {
  // Under the per-particle osmosis and the lagged density the mode was
  // measured with (until 2026-12-22). With the library's bulk_mean (D25) and
  // half step (D24) the fresh cell's end point moves with the path by more
  // than this test allows (area 1.5e-3; per particle with the half step
  // 1.3e-3): docs/time-to-solution.md.
  Scene dyn = with_settle("cases/turgor/single_cell/apple_x06_turgor_coarse.toml", false);
  Scene fast = with_settle("cases/turgor/single_cell/apple_x06_turgor_coarse.toml", true);
  as_measured(dyn), as_measured(fast);
  const SweepResult a = sweep(dyn), b = sweep(fast);
  ASSERT_EQ(a.states.size(), 2u);
  ASSERT_EQ(b.states.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const StateRecord &ra = a.states[k], &rb = b.states[k];
    ASSERT_TRUE(ra.result.equilibrium) << ra.result.stop_reason;
    ASSERT_TRUE(rb.result.equilibrium) << rb.result.stop_reason;
    // Each run stops once window-mean areas change by < 1e-4 per window; the
    // creep left at that rate is a few 1e-4 of the area: 1e-3 covers it.
    EXPECT_NEAR(cell_area(rb) / cell_area(ra), 1.0, 1e-3) << "state " << k;
    EXPECT_NEAR(rb.result.final.cells[0].pressure / ra.result.final.cells[0].pressure, 1.0, 0.01) << "state " << k;
    EXPECT_NEAR(rb.all.A, ra.all.A, 1e-3) << "A/A0, state " << k;
  }
}

// A seven-cell tissue (a cell and its six neighbours, joined by pectin, with
// relaxation drag as the library tissues have), fresh and dried to 0.6 under
// the turgor-controlled reading. Compared as the sweep reports it: the mean
// cell area, A/A0 and P/P0. Single cells of a tissue can trade area among
// themselves at equal pressure (the fresh 17-cell mini tissue: mean area
// within 7e-4, single cells up to 9e-3), so cell by cell is not the claim.
// Under the per-particle osmosis and lagged density the mode was measured
// with: under the library's bulk_mean (D25) and half step (D24) the
// dynamics' fresh state settles several times sooner and this tissue takes
// more steps fast than in dynamics (54,600 against 45,100, A/A0 1.03e-3
// apart at 0.6; docs/time-to-solution.md).
TEST(FastSettle, TissueReachesTheDynamicsEquilibrium) {
  Scene dyn = with_settle("cases/turgor/tissue/apple_mini_turgor_quick.toml", false);
  as_measured(dyn);
  dyn.layout.row_counts = {2, 3, 2};
  dyn.layout.removed = {};
  dyn.states = {1.0, 0.6};
  Scene fast = dyn;
  fast.fast_settle = true;
  const SweepResult a = sweep(dyn), b = sweep(fast);
  ASSERT_EQ(a.states.size(), 2u);
  ASSERT_EQ(b.states.size(), 2u);
  auto mean_area = [](const StateRecord& r) {
    double s = 0;
    for (const auto& c : r.result.final.cells) s += c.shape.A;
    return s / static_cast<double>(r.result.final.cells.size());
  };
  long steps_a = 0, steps_b = 0;
  for (size_t k = 0; k < 2; ++k) {
    const StateRecord &ra = a.states[k], &rb = b.states[k];
    ASSERT_TRUE(ra.result.equilibrium) << ra.result.stop_reason;
    ASSERT_TRUE(rb.result.equilibrium) << rb.result.stop_reason;
    EXPECT_NEAR(mean_area(rb) / mean_area(ra), 1.0, 1e-3) << "state " << k;
    EXPECT_NEAR(rb.all.A, ra.all.A, 1e-3) << "A/A0, state " << k;
    EXPECT_NEAR(rb.all.P, ra.all.P, 1e-3) << "P/P0, state " << k;
    steps_a += ra.result.steps, steps_b += rb.result.steps;
  }
  EXPECT_LT(steps_b, steps_a) << "the fast mode took more steps";
}
