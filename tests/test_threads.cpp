// Thread-count independence: the force loops gather per particle in a fixed
// order, so one and two OpenMP threads must give the same trajectory.
#include <gtest/gtest.h>
#include <omp.h>

#include "helpers.hpp"
#include "model/omp_defs.hpp"
#include "model/registry.hpp"

namespace drycell {
namespace {

// Six cells at 12 wall particles a side: 2274 particles and 6 cells, above the
// thresholds (kOmpParticles, kOmpCells) where the neighbour build, the SPH and
// contact loops and the wall loops go parallel. rows {4, 4, 4} (12 cells) is
// also above kOmpParticlesLight, where the integrator's kick and drift, the
// per-cell mass sum and relaxation_damping go parallel.
State run(int threads, int steps, std::vector<int> rows = {3, 3}) {
  omp_set_num_threads(threads);
  State s = test::make_state(test::apple(), 12, std::move(rows));
  test::perturb(s, 31337, 0.05 * s.c.x0, 0.0);
  s.c.relaxation_time = 1e-5;
  const std::vector<std::string> list = {
      "continuity", "equation_of_state", "pressure_force", "viscous_force", "osmotic_mass_transfer",
      "wall_stiffness", "wall_damping", "wall_bending", "wall_fluid_repulsion", "wall_fluid_attraction",
      "wall_wall_repulsion", "cell_height", "smoothing_length", "pectin", "cell_cell_repulsion",
      "relaxation_damping"};
  EXPECT_EQ(check_effect_list(list), "");
  Simulation sim(std::move(s), list);
  const double dt = 2e-9;  // the paper's step; the stability limit here is ~5e-9
  for (int n = 0; n < steps; ++n) sim.step(dt);
  return sim.state();
}

// Two threads really run: with OMP_THREAD_LIMIT=1 or a one-core limit the
// comparison would be of two serial runs and show nothing.
bool two_threads_run() {
  omp_set_num_threads(2);
  int team = 0;
#pragma omp parallel
  {
#pragma omp single
    team = omp_get_num_threads();
  }
  return team == 2;
}

TEST(Threads, AboveTheLightThresholdTheSameBits) {
  if (!two_threads_run()) GTEST_SKIP() << "OpenMP gives this process one thread: nothing to compare";
  const State a = run(1, 300, {4, 4, 4}), b = run(2, 300, {4, 4, 4});
  ASSERT_GT(a.p.size(), kOmpParticlesLight);
  RecordProperty("particles", a.p.size());
  EXPECT_EQ((a.p.x - b.p.x).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.p.v - b.p.v).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.p.mass - b.p.mass).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Threads, OneAndTwoThreadsGiveTheSameTrajectory) {
  if (!two_threads_run()) GTEST_SKIP() << "OpenMP gives this process one thread: nothing to compare";
  const int steps = 600;
  const State a = run(1, steps), b = run(2, steps);
  ASSERT_GT(a.p.size(), kOmpParticles);
  ASSERT_GT(static_cast<int>(a.cells.size()), kOmpCells);
  // The run moved the particles (the hexagons start inflating).
  double moved = 0;
  State s0 = test::make_state(test::apple(), 12, {3, 3});
  test::perturb(s0, 31337, 0.05 * s0.c.x0, 0.0);
  for (int i = 0; i < a.p.size(); ++i) moved = std::max(moved, (a.p.x.col(i) - s0.p.x.col(i)).norm());
  EXPECT_GT(moved, 0.01 * a.c.x0);
  RecordProperty("max_displacement_over_x0", test::sci(moved / a.c.x0));
  // Same operations in the same order: expect bitwise equality; allow 1e-12 of
  // the cell size for a compiler that contracts differently per thread count.
  const double scale = a.mat.D0;
  const double dx = (a.p.x - b.p.x).cwiseAbs().maxCoeff();
  const double dv = (a.p.v - b.p.v).cwiseAbs().maxCoeff();
  const double dm = (a.p.mass - b.p.mass).cwiseAbs().maxCoeff();
  EXPECT_LE(dx, 1e-12 * scale) << "max |dx| = " << dx;
  EXPECT_LE(dv, 1e-12 * a.p.v.cwiseAbs().maxCoeff()) << "max |dv| = " << dv;
  EXPECT_LE(dm, 1e-12 * a.p.mass.maxCoeff()) << "max |dm| = " << dm;
  RecordProperty("max_dx", test::sci(dx));
}

}  // namespace
}  // namespace drycell
