// The stability guard catches injected faults and says where and when; a run
// that blows up is marked unstable and writes no results.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "helpers.hpp"
#include "driver/run.hpp"
#include "model/monitors.hpp"
#include "model/run_state.hpp"
#include "validation/results.hpp"

using namespace drycell;
using namespace drycell::test;

namespace {

State settled_cell() {
  State s = make_state(apple(), 6);
  for (int i = 0; i < s.p.size(); ++i) s.p.rho[i] = s.p.is_fluid(i) ? s.mat.rho0 : 0.0;
  return s;
}

int first_fluid(const State& s, int cell) { return s.cells[cell].fluid_begin; }

}  // namespace

TEST(StabilityGuard, CleanSetUpPasses) {
  const State s = settled_cell();
  const Diagnostic d = check_stability(s, StabilityLimits{});
  EXPECT_FALSE(d.unstable) << d.message;
}

TEST(StabilityGuard, CatchesInjectedNaN) {
  State s = settled_cell();
  const int i = first_fluid(s, 0) + 7;
  s.p.x(0, i) = std::nan("");
  s.step = 1234;
  const Diagnostic d = check_stability(s, StabilityLimits{});
  ASSERT_TRUE(d.unstable);
  EXPECT_EQ(d.check, "non_finite");
  EXPECT_EQ(d.particle, i);
  EXPECT_EQ(d.cell, 0);
  EXPECT_EQ(d.step, 1234);
  EXPECT_NE(d.message.find("step 1234"), std::string::npos) << d.message;
}

TEST(StabilityGuard, CatchesFluidPushedThroughTheWall) {
  State s = settled_cell();
  const int i = first_fluid(s, 0);
  const auto poly = wall_polygon(s, 0);
  const Shape sh = polygon_shape(poly);
  // Put the particle 1.1 radii from the centre: outside the ring.
  s.p.x.col(i) = sh.centroid + Eigen::Vector2d(0.55 * sh.D * 1.1 / 0.5 * 0.5, 0.0);
  ASSERT_FALSE(point_in_polygon(s.p.x.col(i), poly));
  const Diagnostic d = check_stability(s, StabilityLimits{});
  ASSERT_TRUE(d.unstable);
  EXPECT_EQ(d.check, "fluid_escaped");
  EXPECT_EQ(d.particle, i);
}

TEST(StabilityGuard, CatchesWallInsideAnotherCell) {
  State s = make_state(apple(), 6, {2});
  for (int i = 0; i < s.p.size(); ++i) s.p.rho[i] = s.p.is_fluid(i) ? s.mat.rho0 : 0.0;
  const Shape other = polygon_shape(wall_polygon(s, 1));
  const int k = s.cells[0].wall_begin + 3;
  s.p.x.col(k) = other.centroid;  // a wall particle of cell 0 in the middle of cell 1
  const Diagnostic d = check_stability(s, StabilityLimits{});
  ASSERT_TRUE(d.unstable);
  // The fluid test runs first; the moved wall particle can also leave cell 0's
  // own fluid outside its (now folded) ring. Either guard names the fault.
  EXPECT_TRUE(d.check == "cells_interpenetrate" || d.check == "fluid_escaped") << d.check;
}

// The interpenetration guard on its own: the wall particle of cell 0 nearest
// cell 1 pushed just past cell 1's wall. Cell 0's ring only bulges outward,
// so every fluid particle stays inside its own wall and only this guard can fire.
TEST(StabilityGuard, NamesAWallParticleJustInsideItsNeighbour) {
  State s = make_state(apple(), 6, {2});
  for (int i = 0; i < s.p.size(); ++i) s.p.rho[i] = s.p.is_fluid(i) ? s.mat.rho0 : 0.0;
  const auto other = wall_polygon(s, 1);
  const Eigen::Vector2d centre = polygon_shape(other).centroid;
  int k = -1;
  for (int i = s.cells[0].wall_begin; i < s.cells[0].wall_begin + s.cells[0].wall_count; ++i)
    if (k < 0 || (s.p.x.col(i) - centre).norm() < (s.p.x.col(k) - centre).norm()) k = i;
  const Eigen::Vector2d from = s.p.x.col(k);
  double t = 0;
  while (t < 1 && !point_in_polygon(from + t * (centre - from), other)) t += 0.005;
  ASSERT_LT(t, 1);
  s.p.x.col(k) = from + (t + 0.01) * (centre - from);  // a hair inside cell 1
  for (int c = 0; c < 2; ++c) {
    const auto poly = wall_polygon(s, c);
    for (int i = s.cells[c].fluid_begin; i < s.cells[c].fluid_begin + s.cells[c].fluid_count; ++i)
      ASSERT_TRUE(point_in_polygon(s.p.x.col(i), poly)) << "fluid " << i << " left cell " << c;
  }
  const Diagnostic d = check_stability(s, StabilityLimits{});
  ASSERT_TRUE(d.unstable);
  EXPECT_EQ(d.check, "cells_interpenetrate") << d.message;
  EXPECT_EQ(d.cell, 0);
  EXPECT_EQ(d.particle, k);
  EXPECT_NE(d.message.find("inside cell 1"), std::string::npos) << d.message;
}

TEST(StabilityGuard, CatchesDensityOutOfBand) {
  State s = settled_cell();
  const int i = first_fluid(s, 0) + 3;
  s.p.rho[i] = 1.4 * s.mat.rho0;
  const Diagnostic d = check_stability(s, StabilityLimits{});
  ASSERT_TRUE(d.unstable);
  EXPECT_EQ(d.check, "density_band");
  EXPECT_NEAR(d.value, 1.4, 1e-12);
}

TEST(StabilityGuard, CatchesRunawaySpeed) {
  State s = settled_cell();
  const int i = first_fluid(s, 0) + 5;
  s.p.v(1, i) = 100.0;  // m/s: 0.27 of the sound speed (374 m/s)
  const Diagnostic d = check_stability(s, StabilityLimits{});
  ASSERT_TRUE(d.unstable);
  EXPECT_EQ(d.check, "runaway_speed");
  EXPECT_NE(d.message.find("particle " + std::to_string(i) + " (fluid)"), std::string::npos) << d.message;
}

// The message says what kind of particle fired and in what state its cell's
// fluid was: a wall giving way at the dry end sits beside a fluid in tension.
TEST(StabilityGuard, NamesTheParticleKindAndItsCellsFluid) {
  State s = settled_cell();
  const Cell& c = s.cells[0];
  for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i)
    s.p.rho[i] = 0.96 * s.mat.rho0, s.p.pressure[i] = -4.0e6;
  const int w = c.wall_begin + 2;
  s.p.v(0, w) = 60.0;
  const Diagnostic d = check_stability(s, StabilityLimits{});
  ASSERT_TRUE(d.unstable);
  EXPECT_EQ(d.check, "runaway_speed");
  EXPECT_EQ(d.particle, w);
  EXPECT_NE(d.message.find("particle " + std::to_string(w) + " (wall)"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("cell 0's fluid at mean rho/rho0 0.96, mean pressure -4 MPa"), std::string::npos)
      << d.message;
}

// A NaN injected mid-run stops the state at the next check with the step.
TEST(StabilityGuard, RunStopsAtInjectedNaN) {
  const Scene sc = load_scene(source_path("cases/turgor/single_cell/apple_fresh_turgor_coarse.toml"));
  Simulation sim(scene_start_state(sc), sc.effects_fresh);
  for (int n = 0; n < 250; ++n) sim.step(sc.run.dt);
  sim.state().p.v(0, sim.state().cells[0].fluid_begin) = std::nan("");
  RunControl rc = sc.run;
  rc.max_steps = 1000;
  const StateResult r = run_state(sim, 1.0, 1.0, sc.drying, rc, nullptr);
  EXPECT_EQ(r.stop_reason, "unstable");
  EXPECT_FALSE(r.equilibrium);
  EXPECT_EQ(r.diag.check, "non_finite");
  EXPECT_EQ(r.diag.step, 250);  // caught at the first check, before any step
}

// A time step ten times the acoustic limit blows the cell up; the guard
// catches it, the state folder holds the diagnostic and the last good state,
// and no result files.
TEST(StabilityGuard, UnstableRunWritesNoResults) {
  namespace fs = std::filesystem;
  const fs::path dir = drycell::test::temp_path("drycell_unstable_test");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream in(source_path("cases/turgor/single_cell/apple_fresh_turgor_coarse.toml"));
  std::stringstream txt;
  txt << in.rdbuf();
  std::string t = txt.str();
  const std::string from = "dt = 5e-9", to = "dt = 1e-7";
  ASSERT_NE(t.find(from), std::string::npos);
  t.replace(t.find(from), from.size(), to);
  const std::string mat = "material = \"../../materials/apple.toml\"";
  ASSERT_NE(t.find(mat), std::string::npos);
  t.replace(t.find(mat), mat.size(), "material = \"" + source_path("cases/materials/apple.toml") + "\"");
  std::ofstream((dir / "case.toml").string()) << t;
  const Scene sc = load_scene((dir / "case.toml").string());
  RunOptions opt;
  opt.out_dir = (dir / "out").string();
  const SweepResult res = run_scene(sc, opt);
  ASSERT_EQ(res.states.size(), 1u);
  const auto& r = res.states[0].result;
  EXPECT_EQ(r.stop_reason, "unstable") << r.diag.message;
  EXPECT_FALSE(res.all_equilibrium);
  const fs::path st = dir / "out" / "state_1.00";
  EXPECT_TRUE(fs::exists(st / "summary.json"));
  EXPECT_TRUE(fs::exists(st / "unstable.xyz"));
  EXPECT_TRUE(fs::exists(st / "last_good.xyz"));
  EXPECT_FALSE(fs::exists(st / "cells.csv"));
  EXPECT_FALSE(fs::exists(st / "final.xyz"));
  std::ifstream js((st / "summary.json").string());
  std::stringstream j;
  j << js.rdbuf();
  EXPECT_NE(j.str().find("\"diagnostic\""), std::string::npos);
  // No measured numbers of the blown-up state: no "final" block in the
  // summary, and NaN in every measured column of the sweep table.
  EXPECT_EQ(j.str().find("\"final\""), std::string::npos);
  EXPECT_EQ(j.str().find("x_over_x0_measured"), std::string::npos);
  validation::CaseRun cr;
  cr.folder = (dir / "out").string();
  validation::read_results(cr);
  ASSERT_EQ(cr.states.size(), 1u);
  EXPECT_EQ(cr.states[0].stop_reason, "unstable");
  EXPECT_TRUE(std::isnan(cr.states[0].A));
  EXPECT_TRUE(std::isnan(cr.states[0].x_measured));
  EXPECT_TRUE(std::isnan(cr.states[0].consistency));
  EXPECT_EQ(cr.states[0].steps, r.steps);
  fs::remove_all(dir);
}

namespace drycell {
namespace {

// The guard also runs after every step that rebuilt the neighbour lists, not
// only every check_interval steps: a state blowing up between checks rebuilds
// often and its lists grow towards n^2 pairs (a paper-resolution grape tissue
// spent many minutes in such builds before this). The cell of the test above,
// checked only every 1,000 steps, is caught within a few steps.
TEST(StabilityGuard, CaughtAfterARebuildBetweenChecks) {
  Scene sc = load_scene(source_path("cases/turgor/single_cell/apple_fresh_turgor_coarse.toml"));
  sc.run.dt = 1e-7;  // ten times the acoustic limit
  sc.run.check_interval = 1000;
  const auto dir = test::fresh_temp_dir("guard_after_rebuild");
  RunOptions opt;
  opt.out_dir = (dir / "out").string();
  const SweepResult res = run_scene(sc, opt);
  ASSERT_EQ(res.states.size(), 1u);
  const auto& d = res.states[0].result.diag;
  ASSERT_TRUE(d.unstable);
  EXPECT_LT(d.step, 1000) << d.message;
  EXPECT_NE(d.check, "non_finite") << "caught only once it was NaN: " << d.message;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace drycell
