// The two choices that keep the SPH fluid regular in dried cells
// (docs/model-decisions.md D17, D25): the smoothing length that follows the
// fluid's own spacing, and osmosis driven by the cell's mean pressure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "helpers.hpp"
#include "model/registry.hpp"

namespace drycell {
namespace {

// h = h0 at set-up (every m/rho* = x0^2); when every particle's volume
// falls to a quarter, h halves, whatever the wall polygon does.
TEST(FluidSpacingSmoothing, FollowsTheParticleVolume) {
  State s = test::make_state(test::apple(), 6, {1});
  const double h0 = s.c.h0;
  {
    Simulation sim(s, {"smoothing_length_fluid_spacing"});
    sim.compute_rates(1e-9);
    EXPECT_NEAR(sim.state().h, h0, 1e-12 * h0);
  }
  for (int i = 0; i < s.p.size(); ++i)
    if (s.p.is_fluid(i)) s.p.mass[i] *= 0.25;
  Simulation sim(std::move(s), {"smoothing_length_fluid_spacing"});
  sim.compute_rates(1e-9);
  EXPECT_NEAR(sim.state().h, 0.5 * h0, 1e-12 * h0);
  // The cell-diameter law (eq. A.12) does not see the fluid at all.
  State t = test::make_state(test::apple(), 6, {1});
  for (int i = 0; i < t.p.size(); ++i)
    if (t.p.is_fluid(i)) t.p.mass[i] *= 0.25;
  Simulation sim2(std::move(t), {"smoothing_length"});
  sim2.compute_rates(1e-9);
  EXPECT_NEAR(sim2.state().h, h0, 1e-9 * h0);
}

TEST(FluidSpacingSmoothing, TwoLawsForHAreRefused) {
  std::string who;
  const std::string why = check_effect_list({"smoothing_length", "smoothing_length_fluid_spacing"}, &who);
  EXPECT_NE(why.find("two laws for h"), std::string::npos) << why;
  EXPECT_EQ(who, "smoothing_length_fluid_spacing");
}

// Per-particle osmosis (A.18 as printed) spreads the fluid masses of a cell
// whose particles differ in pressure; the cell-mean reading moves the same
// total mass and keeps them equal.
TEST(CellMeanOsmosis, SameCellTotalEqualMasses) {
  auto run = [](bool cell_mean, double* spread) {
    Material m = test::apple();
    m.osmosis_cell_mean = cell_mean;
    State s = test::make_state(m, 6, {1});
    const Cell& c = s.cells[0];
    // A pressure field that varies across the cell: density up by 0 to 1e-3.
    for (int q = 0; q < c.fluid_count; ++q) s.p.rho2d[c.fluid_begin + q] *= 1.0 + 1e-3 * q / c.fluid_count;
    Simulation sim(std::move(s), {"continuity", "equation_of_state", "osmotic_mass_transfer"});
    sim.compute_rates(1e-9);
    const auto& st = sim.state();
    const Cell& cc = st.cells[0];
    double total = 0, lo = 1e300, hi = -1e300;
    for (int i = cc.fluid_begin; i < cc.fluid_begin + cc.fluid_count; ++i) {
      total += st.p.dmass[i];
      lo = std::min(lo, st.p.dmass[i] / st.p.mass[i]);
      hi = std::max(hi, st.p.dmass[i] / st.p.mass[i]);
    }
    *spread = (hi - lo) / std::abs(0.5 * (hi + lo));
    return total;
  };
  double spread_particle = 0, spread_cell = 0;
  const double per_particle = run(false, &spread_particle), per_cell = run(true, &spread_cell);
  // Relative mass rates: per particle they differ by far more than the
  // 1e-3 density spread; per cell only by that spread (dm/dt ~ rho).
  EXPECT_GT(spread_particle, 0.5);
  EXPECT_LT(spread_cell, 2e-3);
  // The cell's total rate agrees to the density-pressure covariance, small.
  EXPECT_NEAR(per_cell, per_particle, 0.02 * std::abs(per_particle));
}

}  // namespace
}  // namespace drycell
