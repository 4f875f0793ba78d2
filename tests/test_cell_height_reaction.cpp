// cell_height_reaction (D36): the fluid's pressure on a cell's top and bottom
// faces acts back on its wall, so the paper's height coupling (eqs. A.14-A.17)
// becomes an energy's gradient (force = -dE/dx and power = -dE/dt are the
// generic tests of test_energy.cpp and test_probe.cpp). What it is for: the
// filled 18-cell apple mini tissue at relaxation_time 1e-5 s keeps a limit
// cycle under the paper's one-way coupling (docs/stability.md, "The mini
// tissue's limit cycle"); with the reaction the same tissue comes to rest.
#include <gtest/gtest.h>

#include <algorithm>

#include "helpers.hpp"
#include "model/neo_hookean.hpp"
#include "model/sweep.hpp"

using namespace drycell;
using namespace drycell::test;

namespace {

// The smoke study's dense variant of the turgor mini tissue (its pore filled),
// fresh state only, at the damping under which it cycles.
Scene filled_mini_tissue(bool reaction) {
  Scene sc = load_scene(source_path("cases/turgor/tissue/apple_mini_turgor_quick.toml"));
  sc.layout.removed = {};
  sc.states = {1.0};
  sc.relaxation_time = 1e-5;
  sc.run.max_time = 3e-4;  // the reaction settles it in 2.3e-4 s; the cycle never does
  if (reaction) {
    auto at = std::find(sc.effects_fresh.begin(), sc.effects_fresh.end(), "cell_height");
    EXPECT_NE(at, sc.effects_fresh.end());
    sc.effects_fresh.insert(at + 1, "cell_height_reaction");
  }
  return sc;
}

StateRecord fresh_state(const Scene& sc) {
  const SweepResult r = run_sweep(sweep_plan(sc), scene_start_state(sc), nullptr);
  EXPECT_EQ(r.states.size(), 1u);
  return r.states.at(0);
}

}  // namespace

TEST(CellHeightReaction, SlopeOfTheHeightIsItsDerivative) {
  for (double lam : {0.5, 0.8, 0.95, 1.0, 1.1, 1.3}) {
    const double d = 1e-6;
    const double fd = (neo_hookean::height_ratio(lam + d) - neo_hookean::height_ratio(lam - d)) / (2 * d);
    EXPECT_NEAR(neo_hookean::height_ratio_slope(lam), fd, 1e-8) << "lambda " << lam;
  }
  EXPECT_DOUBLE_EQ(neo_hookean::height_ratio(1.0), 1.0);
  EXPECT_NEAR(neo_hookean::height_ratio_slope(1.0), 0.0, 1e-15);  // second order about the set-up
}

TEST(CellHeightReaction, FilledMiniTissueComesToRestWhereTheOneWayCouplingCycles) {
  const StateRecord one_way = fresh_state(filled_mini_tissue(false));
  const StateRecord both = fresh_state(filled_mini_tissue(true));
  EXPECT_FALSE(one_way.result.equilibrium) << "the paper's coupling settled (" << one_way.result.steps
                                           << " steps): the cycle this test contrasts is gone";
  EXPECT_EQ(one_way.result.stop_reason, "max_time");
  ASSERT_TRUE(both.result.equilibrium) << both.result.stop_reason << " after " << both.result.steps << " steps";
  EXPECT_LT(both.result.steps, one_way.result.steps);
}
