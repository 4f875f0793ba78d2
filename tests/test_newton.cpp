// Newton's third law, effect by effect: on a perturbed state each pair effect
// alone exerts no net force (and the rotation-invariant ones no net torque).
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "model/registry.hpp"

namespace drycell {
namespace {

using test::Scenario;

struct NewtonCase {
  const char* effect;
  bool torque_free;  // central pair forces or a rotation-invariant energy
};

class Newton : public ::testing::TestWithParam<NewtonCase> {};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

TEST_P(Newton, NetForceVanishes) {
  const NewtonCase nc = GetParam();
  Scenario sc = test::scenario(nc.effect, 20260101);
  ASSERT_EQ(check_effect_list(sc.list), "");
  Simulation sim(std::move(sc.state), sc.list);
  sim.compute_rates(2e-9);
  const State& s = sim.state();

  // The state must exercise the effect: many particles feel a force.
  int loaded = 0;
  for (int i = 0; i < s.p.size(); ++i) loaded += s.p.f.col(i).norm() > 0 ? 1 : 0;
  ASSERT_GE(loaded, 6) << nc.effect << " exerts no force on this state: the test would be empty";

  // Every pair term is evaluated with x_i - x_j = -(x_j - x_i) exactly, so the
  // pair forces cancel up to the round-off of the per-particle sums: ~eps per
  // term, ~20 terms per particle, a random walk over ~100-300 particles, and
  // pair terms up to ~100x the net particle force (pressure in a near-uniform
  // fluid): below 1e-12 of sum |F_i|. A missing or unbalanced reaction force
  // is an O(1) fraction.
  const Eigen::Vector2d F = test::total_force(s);
  const double S = test::sum_abs_force(s);
  RecordProperty("relative_net_force", test::sci(F.norm() / S));
  EXPECT_LE(F.norm(), 1e-12 * S) << nc.effect << ": sum F = " << F.transpose() << ", sum |F| = " << S;

  if (nc.torque_free) {
    Eigen::Vector2d c = s.p.x.rowwise().mean();
    double T = 0, Tabs = 0;
    for (int i = 0; i < s.p.size(); ++i) {
      const double t = cross(s.p.x.col(i) - c, s.p.f.col(i));
      T += t;
      Tabs += std::abs(t);
    }
    EXPECT_LE(std::abs(T), 1e-12 * Tabs) << nc.effect << ": net torque " << T << " of sum |torque| " << Tabs;
  }
}

// Every pair and bonded force of the registry. Torque-free but for the two
// forces along the relative velocity (SPH viscosity, the ring dashpot),
// which are not along the line between the particles.
std::vector<NewtonCase> pair_and_bonded() {
  std::vector<NewtonCase> out;
  for (const auto& e : effect_registry())
    if (e.force == ForceKind::Pair || e.force == ForceKind::Bonded)
      out.push_back({e.name.c_str(), e.name != "viscous_force" && e.name != "wall_damping"});  // rows are static
  return out;
}

INSTANTIATE_TEST_SUITE_P(PairEffects, Newton,
                         ::testing::ValuesIn(pair_and_bonded()),
                         [](const auto& info) { return std::string(info.param.effect); });

}  // namespace
}  // namespace drycell
