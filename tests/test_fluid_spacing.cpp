// The choices that keep the SPH fluid regular in dried cells
// (docs/model-decisions.md D17, D25, D26): the smoothing length that follows
// the fluid's own spacing, osmosis driven by the cell's mean pressure, and
// the artificial stress that stops fluid in tension from pairing up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "helpers.hpp"
#include "model/effects/effects.hpp"
#include "model/measure.hpp"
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
    m.osmosis_pressure = cell_mean ? Material::OsmosisPressure::CellMean : Material::OsmosisPressure::Particle;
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
  // The cell's total rate agrees to the density-pressure covariance, small:
  // 1.7e-4 of the total here (measured 2026-12-24); 1e-3 holds it to that order.
  RecordProperty("relative_difference", test::sci(std::abs(per_cell - per_particle) / std::abs(per_particle)));
  EXPECT_NEAR(per_cell, per_particle, 1e-3 * std::abs(per_particle));
}

// "bulk_mean" (the library's law, D25): every particle of a cell takes in
// water at the rate the mean pressure of its bulk fluid sets, the fluid
// clear of the wall-fluid LJ band; a ring compressed against the wall does
// not stop the inflation early (it did under "cell_mean": YoungLaplace.*).
// The measured turgor pressure is the same mean.
TEST(BulkMeanOsmosis, TheFluidClearOfTheWallSetsTheRate) {
  Material m = test::apple();
  m.osmosis_pressure = Material::OsmosisPressure::BulkMean;
  State s = test::make_state(m, 8, {1});
  const Cell& c = s.cells[0];
  const double band2 = std::pow(osmosis_wall_band(s), 2);
  auto near_wall = [&](const State& st, int i) {
    for (int k = c.wall_begin; k < c.wall_begin + c.wall_count; ++k)
      if ((st.p.x.col(k) - st.p.x.col(i)).squaredNorm() <= band2) return true;
    return false;
  };
  // The ring next to the wall compressed by 1 %: its pressure far above the bulk's.
  int n_ring = 0;
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i)
    if (near_wall(s, i)) s.p.rho2d[i] *= 1.01, ++n_ring;
  ASSERT_GT(n_ring, 0);
  ASSERT_LT(n_ring, c.fluid_count);
  auto rates = [&](Material::OsmosisPressure law) {
    State st = s;
    st.mat.osmosis_pressure = law;
    Simulation sim(std::move(st), {"continuity", "equation_of_state", "osmotic_mass_transfer"});
    sim.compute_rates(1e-9);
    return std::make_pair(sim.state(), measure_cell(sim.state(), sim.neighbours(), 0, false));
  };
  const auto [b, mc] = rates(Material::OsmosisPressure::BulkMean);
  const auto cell = rates(Material::OsmosisPressure::CellMean).first;
  double P_bulk = 0, P_all = 0;
  int n_bulk = 0;
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
    P_all += b.p.pressure[i];
    if (!near_wall(b, i)) P_bulk += b.p.pressure[i], ++n_bulk;
  }
  P_bulk /= n_bulk, P_all /= c.fluid_count;
  ASSERT_GT(P_all - P_bulk, 1e4);  // the ring raises the cell mean by > 10 kPa
  // Same rate per unit density everywhere, set by the bulk: the ratio of the
  // two laws' rates is (P_bulk + Pi) / (P_all + Pi) in every particle.
  const double Pi = b.cells[0].Pi;
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
    const double r_bulk = b.p.dmass[i] / b.p.rho[i], r_cell = cell.p.dmass[i] / cell.p.rho[i];
    EXPECT_NEAR(r_bulk / r_cell, (P_bulk + Pi) / (P_all + Pi), 1e-9) << "particle " << i;
  }
  EXPECT_NEAR(mc.turgor_pressure, P_bulk, 1e-9 * std::abs(P_bulk));
  EXPECT_NEAR(mc.pressure, P_all, 1e-9 * std::abs(P_all));
}

// The artificial stress acts only where the fluid is in tension: on a fluid
// in compression it adds nothing; where a pair of particles in tension is
// close, it pushes them apart.
TEST(ArtificialStress, OnlyInTensionAndRepulsive) {
  State s = test::make_state(test::apple(), 6, {1});
  const Cell& c = s.cells[0];
  const int a = c.fluid_begin + c.fluid_count / 2, b = a + 1;
  s.p.x.col(b) = s.p.x.col(a) + Eigen::Vector2d(0.3 * s.c.x0, 0.0);  // a close pair
  auto forces = [](State st) {
    Simulation sim(std::move(st), {"continuity", "equation_of_state", "artificial_stress"});
    sim.compute_rates(1e-9);
    return Eigen::Matrix2Xd(sim.state().p.f);
  };
  const Eigen::Matrix2Xd f_turgid = forces(s);  // P = P_T = 200 kPa everywhere
  EXPECT_EQ(f_turgid.norm(), 0.0);
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) s.p.rho2d[i] *= 0.99;  // P = P_T - 1.36 MPa < 0
  const Eigen::Matrix2Xd f = forces(s);
  const Eigen::Vector2d ab = s.p.x.col(b) - s.p.x.col(a);
  EXPECT_LT(f.col(a).dot(ab), 0.0);  // a pushed away from b
  EXPECT_GT(f.col(b).dot(ab), 0.0);
}

// Fluid cohesion (D30) evaluates its pair shape from a table of cubic
// pieces, not libm's cos (the cosine was 40 % of a dried paper tissue's
// step). On a grid 37 times finer than the table's and at its nodes it is
// the cosine to 2e-12 (the pieces' error bound is 1.2e-12); beyond H it is 0.
TEST(FluidCohesion, ShapeTableIsTheCosine) {
  const double H = 3.7e-6;
  double worst = 0;
  for (int k = 0; k < 37 * 1024; ++k) {
    const double r = H * k / (37.0 * 1024);
    worst = std::max(worst, std::abs(effects::cohesion_shape(r, H) - std::cos(1.5 * std::numbers::pi * r / H)));
  }
  EXPECT_LT(worst, 2e-12);
  EXPECT_GT(worst, 0.0);  // a table, not the cosine itself: the test sees which it measures
  EXPECT_EQ(effects::cohesion_shape(H, H), 0.0);
  EXPECT_EQ(effects::cohesion_shape(1.5 * H, H), 0.0);
  EXPECT_NEAR(effects::cohesion_shape(H / 3, H), 0.0, 1e-12);  // repulsive core ends at H/3
}

// Density diffusion (delta-SPH): nothing on a uniform density; a particle
// denser than its neighbours loses density and they gain it, with the
// volume-weighted sum unchanged (the pair terms cancel).
TEST(DensityDiffusion, SmoothsWithoutCreatingDensity) {
  State s = test::make_state(test::apple(), 6, {1});
  auto rates = [](State st) {
    Simulation sim(std::move(st), {"continuity", "density_diffusion"});
    sim.compute_rates(1e-9);
    return sim.state();
  };
  const State flat = rates(s);
  for (int i = 0; i < flat.p.size(); ++i) EXPECT_EQ(flat.p.drho2d[i], 0.0) << i;
  const Cell& c = s.cells[0];
  const int a = c.fluid_begin + c.fluid_count / 2;
  s.p.rho2d[a] *= 1.01;
  const State bump = rates(s);
  EXPECT_LT(bump.p.drho2d[a], 0.0);
  double weighted = 0, scale = 0;
  int gained = 0;
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) {
    const double V = bump.p.mass[i] / bump.p.rho2d[i];
    weighted += V * bump.p.drho2d[i];
    scale += std::abs(V * bump.p.drho2d[i]);
    gained += (i != a && bump.p.drho2d[i] > 0) ? 1 : 0;
  }
  EXPECT_GE(gained, 4);
  EXPECT_LE(std::abs(weighted), 1e-12 * scale);
}

// The consistency measure sums the kernel the run uses (D34): on the set-up
// lattice (h = 1.2 x0, equal volumes) a full-support particle reads the
// quartic's lattice bias (+0.83 %) or Wendland C2's (+1.8 %), and the pair
// table's gradients change with it.
TEST(KernelChoice, TheConsistencyMeasureAndThePairTableUseTheRunsKernel) {
  // grad_sum: the pair table's F summed; worst: its largest relative
  // departure from the chosen kernel's (1/r) dW/dr at each pair's distance.
  auto interior = [](kernel::Kind k, double& grad_sum, double& worst) {
    State s = test::make_state(test::apple(), 8, {1});
    s.c.kernel = k;
    Simulation sim(std::move(s), {"continuity", "smoothing_length"});
    sim.compute_rates(1e-9);
    const Neighbours& nb = sim.neighbours();
    const State& st = sim.state();
    grad_sum = 0, worst = 0;
    for (int i = 0; i < st.p.size(); ++i)
      for (int q = 0; q < nb.sph_count(i); ++q) {
        const double r = (st.p.x.col(i) - st.p.x.col(nb.sph_j(i)[q])).norm();
        const double F = k == kernel::Kind::Quartic ? kernel::dWdr_over_r(r, st.h)
                                                    : kernel::dWdr_over_r_wendland(r, st.h);
        grad_sum += nb.sph_F(i)[q];
        worst = std::max(worst, std::abs(nb.sph_F(i)[q] - F) / std::abs(F));
      }
    return consistency_error(st, nb, 0);
  };
  double gq = 0, gw = 0, dq = 0, dw = 0;
  const Consistency q = interior(kernel::Kind::Quartic, gq, dq), w = interior(kernel::Kind::WendlandC2, gw, dw);
  EXPECT_LT(dq, 1e-12);
  EXPECT_LT(dw, 1e-12);
  ASSERT_GT(q.n_interior, 0);
  ASSERT_EQ(q.n_interior, w.n_interior);
  EXPECT_NEAR(q.mean_interior, 0.0083, 0.003);
  EXPECT_NEAR(w.mean_interior, 0.0180, 0.003);
  EXPECT_NE(gq, gw);
}

// The pair table's distances (read by fluid_cohesion instead of taking the
// norm again) are the norm of x_i - x_j to the last bit, for every fluid pair
// of a cell within 2h and none beyond, on a fluid jittered off its lattice.
TEST(SphPairTable, DistanceIsTheNormAtEveryPairWithin2h) {
  State s = test::make_state(test::apple(), 8, {1});
  for (int i = 0; i < s.p.size(); ++i)
    if (s.p.is_fluid(i)) s.p.x.col(i) += 0.05 * s.h * Eigen::Vector2d(std::sin(3.7 * i), std::cos(5.3 * i));
  Simulation sim(std::move(s), {"continuity", "smoothing_length"});
  sim.compute_rates(1e-9);
  const Neighbours& nb = sim.neighbours();
  const State& st = sim.state();
  long pairs = 0, brute = 0, unequal = 0;
  for (int i = 0; i < st.p.size(); ++i) {
    for (int q = 0; q < nb.sph_count(i); ++q, ++pairs)
      if (nb.sph_r(i)[q] != (st.p.x.col(i) - st.p.x.col(nb.sph_j(i)[q])).norm()) ++unequal;
    if (!st.p.is_fluid(i)) continue;
    for (int j = 0; j < st.p.size(); ++j)
      if (j != i && st.p.is_fluid(j) && st.p.cell[j] == st.p.cell[i] &&
          (st.p.x.col(i) - st.p.x.col(j)).squaredNorm() < 4 * st.h * st.h)
        ++brute;
  }
  ASSERT_GT(pairs, 1000);
  EXPECT_EQ(unequal, 0);
  EXPECT_EQ(pairs, brute);
}

// The spread the consistency check judges a cell mean with (its sampling
// error sd / sqrt(n)): the sample standard deviation of e_i over the
// interior particles. It lies between the bounds the range sets, and scaling
// every fluid mass by 1.1 (e_i + 1 scales by 1.1) scales it by 1.1.
TEST(ConsistencySpread, IsTheSampleDeviationOfTheInteriorParticles) {
  State s = test::make_state(test::apple(), 8, {1});
  for (int i = 0; i < s.p.size(); ++i)  // an irregular fluid: a spread to measure
    if (s.p.is_fluid(i)) s.p.x(0, i) += 0.05 * s.h * std::sin(1.7 * i);
  Simulation sim(std::move(s), {"continuity", "smoothing_length"});
  sim.compute_rates(1e-9);
  const Consistency c = consistency_error(sim.state(), sim.neighbours(), 0);
  ASSERT_GE(c.n_interior, 3);
  const double range = c.max_interior - c.min_interior, n = c.n_interior;
  EXPECT_GT(range, 1e-4);
  EXPECT_GE(c.sd_interior, range / std::sqrt(2 * (n - 1)) * (1 - 1e-9));
  EXPECT_LE(c.sd_interior, range * std::sqrt(n / (4 * (n - 1))) * (1 + 1e-9));
  State scaled = sim.state();
  for (int i = 0; i < scaled.p.size(); ++i)
    if (scaled.p.is_fluid(i)) scaled.p.mass[i] *= 1.1;
  const Consistency d = consistency_error(scaled, sim.neighbours(), 0);
  EXPECT_NEAR(d.sd_interior, 1.1 * c.sd_interior, 1e-9 * c.sd_interior + 1e-12);
  EXPECT_NEAR(d.mean_interior + 1, 1.1 * (c.mean_interior + 1), 1e-9);
}

}  // namespace
}  // namespace drycell
