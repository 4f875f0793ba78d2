// Force = -dE/dx for every effect that reports a potential energy, by central
// finite differences of Effect::energy on a perturbed state.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "helpers.hpp"
#include "model/registry.hpp"

namespace drycell {
namespace {

using test::Scenario;

class ForceIsMinusGradient : public ::testing::TestWithParam<std::string> {};

// Distance of particle i's pairs in the listed families to `edge` (where an
// energy jumps); infinity if i has no pair.
double distance_to_edge(const State& s, const Neighbours& nb, int i, double edge) {
  double best = std::numeric_limits<double>::infinity();
  for (Family f : {Family::FluidWall, Family::WallFluid}) {
    if (!nb.has(f)) continue;
    for (const int* q = nb.begin(f, i); q != nb.end(f, i); ++q)
      best = std::min(best, std::abs((s.p.x.col(i) - s.p.x.col(*q)).norm() - edge));
  }
  return best;
}

TEST_P(ForceIsMinusGradient, CentralDifferences) {
  const std::string name = GetParam();
  Scenario sc = test::scenario(name, 424242);
  ASSERT_EQ(check_effect_list(sc.list), "");
  Simulation sim(std::move(sc.state), sc.list);
  const Effect* eff = sim.effect(name);
  ASSERT_NE(eff, nullptr);
  sim.compute_rates(0.0);
  State& s = sim.state();
  const Neighbours& nb = sim.neighbours();
  const Eigen::Matrix2Xd F = s.p.f;
  const double x0 = s.c.x0;
  ASSERT_TRUE(eff->energy(s, nb).has_value()) << name << " has no energy()";

  // The wall-fluid attraction is cut off at attraction_range r0, where its
  // energy jumps: probe only particles with every wall-fluid pair at least
  // 1e-3 r0 (1e4 FD steps) from the cut-off.
  const double d = 1e-7 * x0;
  const double cut = s.mat.attraction_range * s.c.r0_wf;
  auto usable = [&](int i) { return name != "wall_fluid_attraction" || distance_to_edge(s, nb, i, cut) > 1e-3 * x0; };

  // Probes: the four most loaded usable particles and four more spread over
  // the particle range among those carrying at least 1e-3 of the largest force.
  std::vector<int> order(s.p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return F.col(a).norm() > F.col(b).norm(); });
  const double Fmax = F.col(order[0]).norm();
  ASSERT_GT(Fmax, 0.0) << name << " exerts no force on this state";
  std::vector<int> probes;
  for (int i : order)
    if (probes.size() < 4 && usable(i)) probes.push_back(i);
  for (int k = 0, picked = 0; k < s.p.size() && picked < 4; ++k) {
    const int i = (k * 37 + 11) % s.p.size();
    if (F.col(i).norm() > 1e-3 * Fmax && usable(i) && std::find(probes.begin(), probes.end(), i) == probes.end()) {
      probes.push_back(i);
      ++picked;
    }
  }
  ASSERT_GE(probes.size(), 6u) << name << ": too few usable probe particles";

  // Tolerance. Central difference truncation is d^2 |F''| / 6 with F varying on
  // the scale of a pair distance (>= 0.5 x0 here): (2e-7)^2 ~ 1e-13 relative.
  // Round-off of the energy difference is ~eps |E| / d; E sums up to a few
  // hundred terms each ~|F| x0, so eps * 300 |F| x0 / (1e-7 x0) ~ 1e-7 |F|max.
  // 1e-6 |F|max covers both; a wrong factor or sign in a force is O(1).
  const double E0 = *eff->energy(s, nb);
  const double roundoff = 100 * std::numeric_limits<double>::epsilon() * std::abs(E0) / d;
  const double tol = std::max(1e-6 * Fmax, roundoff);
  double worst = 0;
  for (int i : probes) {
    for (int a = 0; a < 2; ++a) {
      const double x = s.p.x(a, i);
      s.p.x(a, i) = x + d;
      const double Ep = *eff->energy(s, nb);
      s.p.x(a, i) = x - d;
      const double Em = *eff->energy(s, nb);
      s.p.x(a, i) = x;
      const double fd = -(Ep - Em) / (2 * d);
      worst = std::max(worst, std::abs(fd - F(a, i)) / Fmax);
      EXPECT_NEAR(F(a, i), fd, tol) << name << ": particle " << i << (s.p.is_fluid(i) ? " (fluid)" : " (wall)")
                                    << " component " << a << ", |F|max = " << Fmax;
    }
  }
  RecordProperty("worst_error_over_Fmax", test::sci(worst));
  RecordProperty("roundoff_bound_over_Fmax", test::sci(roundoff / Fmax));
}

INSTANTIATE_TEST_SUITE_P(EnergyEffects, ForceIsMinusGradient,
                         ::testing::ValuesIn(effects_with_energy()),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace drycell
