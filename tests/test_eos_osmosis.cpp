// Signs and values of the equation of state (P = P_T + K[(rho/rho0)^7 - 1])
// and of the osmotic mass transfer (dm/dt = -(A_c L_p rho / n_f)(P + Pi)).
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"
#include "model/registry.hpp"

namespace drycell {
namespace {

TEST(EquationOfState, PressureSignAroundReferenceDensity) {
  State s = test::make_state(test::apple(), 6, {1});
  const Cell& c = s.cells[0];
  const double rho0 = s.mat.rho0, Z = c.Z, PT = c.P_T, K = s.mat.K;
  // Three bands of fluid: compressed, at rho0, expanded (by 0.1 %).
  const int i_hi = c.fluid_begin, i_eq = c.fluid_begin + 1, i_lo = c.fluid_begin + 2;
  s.p.rho2d[i_hi] = 1.001 * rho0 * Z;
  s.p.rho2d[i_lo] = 0.999 * rho0 * Z;
  Simulation sim(std::move(s), {"continuity", "equation_of_state"});
  sim.compute_rates(2e-9);
  const auto& p = sim.state().p;
  EXPECT_GT(p.pressure[i_hi], PT);
  EXPECT_LT(p.pressure[i_lo], PT);
  // Values: 7 K (0.001) ~ 1.4e5 Pa either way; the formula is evaluated from
  // rho = rho*/Z, exact to ~1e-15 relative, times 7 K: 1e-6 Pa.
  EXPECT_NEAR(p.pressure[i_hi], PT + K * (std::pow(p.rho[i_hi] / rho0, 7) - 1), 1e-6);
  EXPECT_NEAR(p.pressure[i_lo], PT + K * (std::pow(p.rho[i_lo] / rho0, 7) - 1), 1e-6);
  // rho* = rho0 Z: rho = (rho0 Z)/Z may differ from rho0 by one rounding,
  // giving P - P_T ~ 7 K eps ~ 3e-8 Pa.
  EXPECT_NEAR(p.pressure[i_eq], PT, 7 * K * 4e-16);
}

TEST(EquationOfState, ExactlyTurgorAtReferenceDensity) {
  // Applied directly to a state whose rho is exactly rho0: q^7 - 1 = 0 exactly.
  State s = test::make_state(test::apple(), 4, {1});
  auto effects = make_effects({"equation_of_state"});
  Neighbours nb;
  for (int i = 0; i < s.p.size(); ++i) s.p.rho[i] = s.mat.rho0;
  s.cells[0].P_T = 123456.0;
  effects[0]->apply(s, nb, 0.0);
  for (int i = s.cells[0].fluid_begin; i < s.cells[0].fluid_begin + s.cells[0].fluid_count; ++i)
    EXPECT_EQ(s.p.pressure[i], 123456.0) << "particle " << i;
}

// One cell at uniform density rho = q rho0 with zero velocities (so continuity
// adds nothing): returns the state after compute_rates.
State osmosis_state(double q) {
  State s = test::make_state(test::apple(), 6, {1});
  for (int i = 0; i < s.p.size(); ++i)
    if (s.p.is_fluid(i)) s.p.rho2d[i] = q * s.mat.rho0 * s.cells[0].Z;
  Simulation sim(std::move(s), {"continuity", "equation_of_state", "osmotic_mass_transfer"});
  sim.compute_rates(2e-9);
  return sim.state();
}

void check_osmosis(double q, int expected_sign) {
  const State s = osmosis_state(q);
  const Cell& c = s.cells[0];
  // A_c: side plus both faces of the cylinder, from the wall polygon.
  const Shape sh = polygon_shape(wall_polygon(s, 0));
  const double Ac = sh.P * c.Z + 2 * sh.A;
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
    const double P = s.p.pressure[i];
    ASSERT_EQ((P + c.Pi > 0) - (P + c.Pi < 0), -expected_sign) << "set-up: P + Pi has the wrong sign";
    const double dm = s.p.dmass[i];
    EXPECT_EQ((dm > 0) - (dm < 0), expected_sign) << "particle " << i << ": P + Pi = " << P + c.Pi << ", dm/dt = " << dm;
    // Value of eq. A.18 (A_c from the same polygon: round-off only).
    const double expect = -(Ac * s.mat.L_p * s.p.rho[i] / c.fluid_count) * (P + c.Pi);
    EXPECT_NEAR(dm, expect, 1e-12 * std::abs(expect)) << "particle " << i;
    // The density follows the mass at constant particle volume: continuity
    // adds exactly 0 (v = 0), so drho*/dt = rho*/m dm/dt to round-off.
    EXPECT_NEAR(s.p.drho2d[i], s.p.rho2d[i] / s.p.mass[i] * dm, 1e-14 * std::abs(s.p.rho2d[i] / s.p.mass[i] * dm))
        << "particle " << i;
  }
}

// P_T = -Pi = 200 kPa: below rho0, P + Pi < 0 and water flows in.
TEST(Osmosis, UnderPressureDrawsWaterIn) { check_osmosis(0.999, +1); }
// Above rho0, P + Pi > 0 and water leaves.
TEST(Osmosis, OverPressureDrivesWaterOut) { check_osmosis(1.001, -1); }

TEST(Osmosis, NoFlowAtTurgorEquilibrium) {
  // rho0 with P_T = -Pi: P + Pi is 0 up to the one rounding of rho*/Z (~3e-8 Pa),
  // so the flow is ~1e-13 of the flow at 0.1 % compression.
  const State eq = osmosis_state(1.0), off = osmosis_state(1.001);
  const Cell& c = eq.cells[0];
  ASSERT_GT(c.fluid_count, 1);
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i)
    EXPECT_LE(std::abs(eq.p.dmass[i]), 1e-10 * std::abs(off.p.dmass[i])) << "particle " << i;
}

}  // namespace
}  // namespace drycell
