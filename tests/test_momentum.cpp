// A closed system keeps its total momentum: a single cell (and a small
// tissue) stepped with every momentum-conserving effect from a perturbed state.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "model/registry.hpp"

namespace drycell {
namespace {

struct Momentum {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double abs = 0;  // sum m |v|
};

Momentum momentum(const State& s) {
  Momentum m;
  for (int i = 0; i < s.p.size(); ++i) {
    m.p += s.p.mass[i] * s.p.v.col(i);
    m.abs += s.p.mass[i] * s.p.v.col(i).norm();
  }
  return m;
}

void remove_net_momentum(State& s) {
  const Momentum m = momentum(s);
  const double M = s.p.mass.sum();
  for (int i = 0; i < s.p.size(); ++i) s.p.v.col(i) -= m.p / M;
}

// Steps `steps` times and checks sum m v stays ~0. Each step changes the
// momentum by dt sum F: pair forces cancel to ~1e-13 of sum |F| (see
// test_newton), and the update m (v + dt F/m) rounds at ~eps of m |v|. The
// bound is 1e-12 of the larger of sum m|v| and the impulse sum_steps dt sum|F|,
// far below what one unbalanced force term would leave (O(1) of the impulse).
void run_and_check(State s, const std::vector<std::string>& list, int steps, double dt) {
  ASSERT_EQ(check_effect_list(list), "");
  remove_net_momentum(s);
  Simulation sim(std::move(s), list);
  double impulse = 0, worst = 0;
  for (int n = 0; n < steps; ++n) {
    sim.step(dt);
    impulse += dt * test::sum_abs_force(sim.state());
    const Momentum m = momentum(sim.state());
    const double scale = std::max(m.abs, impulse);
    worst = std::max(worst, m.p.norm() / scale);
    ASSERT_LE(m.p.norm(), 1e-12 * scale) << "step " << n << ": sum m v = " << m.p.transpose()
                                         << ", sum m|v| = " << m.abs << ", impulse = " << impulse;
  }
  // The run must have moved things: forces acted and particles kept moving.
  const Momentum m = momentum(sim.state());
  EXPECT_GT(impulse, 0.1 * m.abs);
  EXPECT_GT(m.abs, 0.0);
  ::testing::Test::RecordProperty("worst_relative_momentum", test::sci(worst));
}

TEST(Momentum, ClosedCellConservesMomentum) {
  State s = test::make_state(test::apple(), 6, {1});
  test::perturb(s, 7, 0.1 * s.c.x0, 0.05);
  test::perturb_density(s, 8, 0.01);
  run_and_check(std::move(s),
                {"continuity", "equation_of_state", "pressure_force", "viscous_force", "wall_stiffness",
                 "wall_bending", "wall_fluid_repulsion", "wall_fluid_attraction", "wall_wall_repulsion",
                 "cell_height", "smoothing_length"},
                400, 5e-9);
}

TEST(Momentum, SmallTissueConservesMomentum) {
  // Three cells with the tissue forces and the (momentum-conserving) dashpots.
  State s = test::make_state(test::apple(), 6, {2, 1});
  test::perturb(s, 9, 0.1 * s.c.x0, 0.05);
  test::perturb_density(s, 10, 0.01);
  run_and_check(std::move(s),
                {"continuity", "equation_of_state", "pressure_force", "viscous_force", "wall_stiffness",
                 "wall_damping", "wall_bending", "wall_fluid_repulsion", "wall_fluid_attraction",
                 "wall_wall_repulsion", "cell_height", "smoothing_length", "pectin", "cell_cell_repulsion"},
                300, 5e-9);
}

}  // namespace
}  // namespace drycell
