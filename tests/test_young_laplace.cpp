// Young-Laplace for the turgid cell: the fresh apple cell (coarse case) run to
// turgor equilibrium carries its fluid pressure in the wall's hoop tension,
// P Z r = T with T the neo-Hookean element tension G Z0 T0 t(L/L0).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "helpers.hpp"
#include "model/neo_hookean.hpp"
#include "model/run_state.hpp"

namespace drycell {
namespace {

struct HoopBalance {
  double ratio_f = 0, tol = 0;
};

// The fresh coarse apple cell to turgor equilibrium under one osmosis law;
// P Z r_f / T and the tolerance the discretisation allows it.
HoopBalance hoop_balance(Material::OsmosisPressure law) {
  Scene sc = load_scene(test::source_path("cases/turgor/single_cell/apple_fresh_turgor_coarse.toml"));
  sc.material.osmosis_pressure = law;
  EXPECT_EQ(sc.states.front(), 1.0);
  Simulation sim(scene_start_state(sc), sc.effects_fresh);
  DryingControl dry = sc.drying;
  dry.ramp_time = 0;  // as run_scene does for the fresh state
  const StateResult res = run_state(sim, 1.0, 1.0, dry, sc.run, nullptr);
  EXPECT_TRUE(res.equilibrium) << "stop: " << res.stop_reason << " " << res.diag.message;
  if (!res.equilibrium) return {};

  const State& s = sim.state();
  const Cell& c = s.cells[0];
  const CellMetrics& m = res.final.cells[0];
  // The pressure osmosis holds at -Pi and the cell height it acts over: the
  // bulk fluid's under "bulk_mean"; the ring of fluid in LJ contact with the
  // wall is compressed above it (cell mean 308 kPa against 200 kPa, D25).
  const double P = m.turgor_pressure, Z = c.Z;
  // Hoop tension: mean over elements of the neo-Hookean tension (wall
  // contraction acts only in dried states; bending moments k_b/L ~ 1e-8 N and
  // the dashpots at rest are negligible against ~1.5e-3 N).
  double t = 0;
  for (int e = 0; e < c.wall_count; ++e)
    t += neo_hookean::tension((s.p.x.col(c.wall(e + 1)) - s.p.x.col(c.wall(e))).norm() / c.L0[e]);
  const double T = s.c.wall_stiffness * t / c.wall_count;
  // Radius of the fluid region: its particle areas m/rho* summed.
  double Af = 0;
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) Af += s.p.mass[i] / s.p.rho2d[i];
  const double r_f = std::sqrt(Af / std::numbers::pi), r_w = std::sqrt(m.shape.A / std::numbers::pi);
  const double ratio_f = P * Z * r_f / T, ratio_w = P * Z * r_w / T;

  // Turgor equilibrium itself: P within the 1 % pressure criterion of -Pi.
  EXPECT_NEAR(P, -c.Pi, 0.011 * std::abs(c.Pi));
  // Tolerance from the discretisation, not from the measured ratio. The fluid
  // pressure is handed to the wall across the outermost particle layer: a
  // particle's area reaches x0/2 beyond its centre, and the SPH support is cut
  // off there, so the radius at which the load acts is defined only to within
  // half a spacing. That is x0/(2 r_f) = 8.6 % at 6 wall particles a side,
  // plus the 1 % pressure criterion of the equilibrium. (Measured P Z r_f / T:
  // 1.065 at 6 a side, 1.010 at 8, 1.037 at 10, 1.017 at 12, each inside its
  // own x0/(2 r_f) of 8.5, 6.3, 5.1, 4.2 %. The excess comes from the
  // truncated SPH support next to the wall: there the pressure pairs' virial
  // falls to 0.79 of 2 P Z A_f at 6 a side, 0.90 at 12.)
  const double tol = 0.5 * s.c.x0 / r_f + 0.01;
  std::cout << "[ Young-Laplace ] law " << static_cast<int>(law) << ": P = " << P << " Pa, Z = " << Z
            << " m, T = " << T << " N, r_f = " << r_f << " m (P Z r_f / T = " << ratio_f << "), r_w = " << r_w
            << " m (P Z r_w / T = " << ratio_w << "), x0 = " << s.c.x0 << " m, steps " << res.steps
            << ", mean fluid pressure " << m.pressure << " Pa\n";
  return {ratio_f, tol};
}

// The library's law (bulk_mean) and eq. A.18 as printed (per particle):
// the wall's hoop tension carries the turgor -Pi.
TEST(YoungLaplace, FreshAppleCellHoopTensionCarriesTurgor) {
  for (auto law : {Material::OsmosisPressure::BulkMean, Material::OsmosisPressure::Particle}) {
    const HoopBalance b = hoop_balance(law);
    EXPECT_NEAR(b.ratio_f, 1.0, b.tol) << "law " << static_cast<int>(law);
  }
}

// Why the cell mean is not the library's law: it stops the inflation when
// the mean of all the fluid is at -Pi, the wall-compressed ring included, so
// the bulk the wall carries sits some 30 % below the turgor (measured
// P Z r_f / T 1.40, 2026-12-22).
TEST(YoungLaplace, CellMeanOsmosisLeavesTheWallUnderloaded) {
  const HoopBalance b = hoop_balance(Material::OsmosisPressure::CellMean);
  EXPECT_GT(b.ratio_f, 1.0 + b.tol);
}

}  // namespace
}  // namespace drycell
