// Two walls spaced wider than the pectin gap T_p (grape at 6 wall particles a
// side: spacing 1.6 T_p). Slid along each other by half a spacing, they can
// close to sqrt(T_p^2 - s^2/4) with every particle pair still T_p apart: the
// particle-pair contact of eq. A.22 (`cell_cell_repulsion`) feels nothing
// there, the wall-line contact (`cell_cell_repulsion_segment`, D35) pushes
// them apart as hard as facing walls at the same gap (docs/stability.md).
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "model/registry.hpp"

namespace drycell {
namespace {

struct Pair {
  State s;
  Eigen::Vector2d n;  // unit normal of the shared side, from cell 0 to cell 1
  double gap;         // of the two wall lines after the move
};

// Two cells side by side; cell 1 moved `slide` along the shared side and in
// towards cell 0 until the nested particle distance is 1.02 T_p (or, with no
// slide, until the facing pairs are `gap` apart).
Pair pressed_pair(bool slide, double gap = 0) {
  Pair p{test::make_state(test::grape(), 6, {2}), Eigen::Vector2d::Zero(), 0};
  State& s = p.s;
  for (const PectinBond& b : s.pectin)
    if (s.p.cell[b.k] != s.p.cell[b.m]) p.n += (s.p.x.col(b.m) - s.p.x.col(b.k)) * (s.p.cell[b.k] == 0 ? 1 : -1);
  p.n.normalize();
  const Eigen::Vector2d u(-p.n.y(), p.n.x());
  const double Tp = s.mat.Tp, half = 0.5 * s.c.x0;
  p.gap = slide ? std::sqrt(std::pow(1.02 * Tp, 2) - half * half) : gap;
  test::shift_cell(s, 1, (slide ? half : 0.0) * u - (Tp - p.gap) * p.n);
  return p;
}

double min_pair_distance(const State& s) {
  double best = 1e300;
  for (int i = 0; i < s.p.size(); ++i)
    for (int j = 0; j < s.p.size(); ++j)
      if (!s.p.is_fluid(i) && !s.p.is_fluid(j) && s.p.cell[i] == 0 && s.p.cell[j] == 1)
        best = std::min(best, (s.p.x.col(i) - s.p.x.col(j)).norm());
  return best;
}

// Contact force on cell 1 along the normal (positive: pushed away from cell 0).
double push_on_cell_1(State s, const Eigen::Vector2d& n, const std::string& contact) {
  Simulation sim(std::move(s), {contact});
  sim.compute_rates(0.0);
  Eigen::Vector2d F = Eigen::Vector2d::Zero();
  for (int i = 0; i < sim.state().p.size(); ++i)
    if (sim.state().p.cell[i] == 1) F += sim.state().p.f.col(i);
  return F.dot(n);
}

TEST(CellContact, TheGridIsWiderThanThePectinGap) {
  const State s = test::make_state(test::grape(), 6, {2});
  EXPECT_GT(s.c.x0, 1.5 * s.mat.Tp) << "the interlock needs a wall spacing above T_p";
}

TEST(CellContact, ParticlePairsLetSlidWallsNest) {
  const Pair nested = pressed_pair(true);
  ASSERT_LT(nested.gap, 0.7 * nested.s.mat.Tp);
  EXPECT_GE(min_pair_distance(nested.s), nested.s.mat.Tp) << "no pair inside the repulsion's range";
  EXPECT_EQ(push_on_cell_1(nested.s, nested.n, "cell_cell_repulsion"), 0.0);
}

TEST(CellContact, TheWallLineHoldsSlidWallsApart) {
  const Pair nested = pressed_pair(true);
  const Pair facing = pressed_pair(false, nested.gap);
  const double seg = push_on_cell_1(nested.s, nested.n, "cell_cell_repulsion_segment");
  const double ref = push_on_cell_1(facing.s, facing.n, "cell_cell_repulsion");
  ASSERT_GT(ref, 0.0) << "facing walls at that gap repel";
  RecordProperty("wall_line_over_facing_pairs", test::sci(seg / ref));
  // The same law at the same wall-line gap; the side's ends differ (a slid
  // corner touches the neighbour's next side), hence not to the bit.
  EXPECT_NEAR(seg / ref, 1.0, 0.25) << "wall-line contact " << seg << " N, facing pairs " << ref << " N";
  // Unslid, the two laws meet: the facing pairs' nearest wall point is the particle.
  EXPECT_NEAR(push_on_cell_1(facing.s, facing.n, "cell_cell_repulsion_segment") / ref, 1.0, 0.25);
}

TEST(CellContact, TheTwoLawsExcludeEachOther) {
  std::string who;
  const std::string why = check_effect_list({"cell_cell_repulsion", "cell_cell_repulsion_segment"}, &who);
  EXPECT_NE(why.find("two laws for the cell-cell contact"), std::string::npos) << why;
  EXPECT_EQ(who, "cell_cell_repulsion_segment");
}

}  // namespace
}  // namespace drycell
