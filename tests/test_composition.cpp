// Effect composition: a scene evaluates exactly the effects it lists; an
// unlisted effect is not constructed, requests no neighbour family and leaves
// no trace in the rates. The registry rejects bad lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "helpers.hpp"
#include "model/registry.hpp"

namespace drycell {
namespace {

const std::vector<std::string> kSingleCellList = {
    "continuity", "equation_of_state", "pressure_force", "viscous_force", "wall_stiffness", "wall_damping",
    "wall_fluid_repulsion", "wall_fluid_attraction", "cell_height", "smoothing_length"};

TEST(Composition, UnlistedEffectsAreNotConstructed) {
  Simulation sim(test::make_state(test::apple(), 6, {1}), kSingleCellList);
  EXPECT_EQ(sim.effects().size(), kSingleCellList.size());
  for (const auto& n : kSingleCellList) EXPECT_TRUE(sim.has(n)) << n;
  for (const char* n : {"wall_bending", "wall_wall_repulsion", "cell_cell_repulsion", "pectin", "osmotic_mass_transfer",
                        "wall_contraction", "wall_drying", "moisture_removal"})
    EXPECT_EQ(sim.effect(n), nullptr) << n;
}

TEST(Composition, OnlyRequestedNeighbourFamiliesAreBuilt) {
  Simulation sim(test::make_state(test::apple(), 6, {1}), kSingleCellList);
  const Neighbours& nb = sim.neighbours();
  EXPECT_TRUE(nb.has(Family::FluidFluid));
  EXPECT_TRUE(nb.has(Family::FluidWall));
  EXPECT_TRUE(nb.has(Family::WallFluid));
  EXPECT_FALSE(nb.has(Family::WallWall)) << "built without wall_wall_repulsion";
  EXPECT_FALSE(nb.has(Family::CellCell)) << "built without cell_cell_repulsion";
  EXPECT_EQ(nb.pair_count(Family::CellCell), 0);
  EXPECT_GT(nb.pair_count(Family::FluidFluid), 0);

  // Wall-only scene: no fluid family at all.
  Simulation walls(test::make_state(test::apple(), 6, {1}), {"wall_stiffness", "wall_bending"});
  for (Family f : {Family::FluidFluid, Family::FluidWall, Family::WallFluid, Family::WallWall, Family::CellCell})
    EXPECT_FALSE(walls.neighbours().has(f)) << static_cast<int>(f);

  // Listing the tissue contact builds its family.
  Simulation tissue(test::make_state(test::apple(), 6, {2, 1}), {"cell_cell_repulsion"});
  EXPECT_TRUE(tissue.neighbours().has(Family::CellCell));
  EXPECT_GT(tissue.neighbours().pair_count(Family::CellCell), 0);
  EXPECT_FALSE(tissue.neighbours().has(Family::FluidFluid));
}

TEST(Composition, UnlistedEffectsLeaveNoTrace) {
  // A perturbed state on which bending, LJ contacts, pressure and osmosis would
  // all act. With only the dashpots listed and every velocity zero, every rate
  // must be exactly zero and the pressures untouched.
  State s = test::make_state(test::apple(), 6, {1});
  test::perturb(s, 5, 0.15 * s.c.x0, 0.0);
  test::perturb_density(s, 6, 0.01);
  for (int i = 0; i < s.p.size(); ++i) s.p.pressure[i] = -12345.0;  // sentinel
  Simulation sim(s, {"wall_damping"});
  sim.compute_rates(2e-9);
  const auto& p = sim.state().p;
  EXPECT_EQ(p.f.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(p.drho2d.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(p.dmass.cwiseAbs().maxCoeff(), 0.0);
  for (int i = 0; i < p.size(); ++i) ASSERT_EQ(p.pressure[i], -12345.0) << "particle " << i;
  EXPECT_EQ(sim.state().h, s.h) << "smoothing_length not listed: h stays";
  EXPECT_EQ(sim.state().cells[0].Z, s.cells[0].Z) << "cell_height not listed: Z stays";

  // The same state with the full set does feel forces (the check above can fail).
  Simulation full(s, {"continuity", "equation_of_state", "pressure_force", "wall_stiffness", "wall_bending",
                      "wall_fluid_repulsion", "osmotic_mass_transfer"});
  full.compute_rates(2e-9);
  EXPECT_GT(full.state().p.f.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(full.state().p.dmass.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Composition, EffectsRunInStageOrderThenRegistryOrder) {
  // Listed in reverse: make_effects sorts geometry, then thermo, then rates,
  // and within a stage keeps the registry's order, not the list's.
  const auto eff = make_effects({"pressure_force", "equation_of_state", "continuity", "smoothing_length", "cell_height"});
  ASSERT_EQ(eff.size(), 5u);
  EXPECT_EQ(eff[0]->name(), "cell_height");
  EXPECT_EQ(eff[1]->name(), "smoothing_length");
  EXPECT_EQ(eff[2]->name(), "equation_of_state");
  EXPECT_EQ(eff[3]->name(), "continuity");
  EXPECT_EQ(eff[4]->name(), "pressure_force");
}

// So a case's list order does not reach the bits: the forces on a wall
// particle are summed in the same order either way.
TEST(Composition, ListOrderDoesNotChangeTheBits) {
  State s = test::make_state(test::apple(), 6, {2, 1});
  record_fresh_reference(s);  // wall_contraction's rest lengths, at X/X0 = 0.6
  for (Cell& c : s.cells) c.x_over_x0 = 0.6;
  test::perturb(s, 11, 0.1 * s.c.x0, 0.01);
  std::vector<std::string> list = {"continuity", "equation_of_state", "pressure_force", "viscous_force",
                                   "wall_stiffness", "wall_bending", "wall_fluid_repulsion", "wall_contraction",
                                   "pectin", "cell_cell_repulsion", "cell_height", "smoothing_length"};
  Simulation a(s, list);
  std::reverse(list.begin(), list.end());
  Simulation b(s, list);
  a.compute_rates(2e-9), b.compute_rates(2e-9);
  EXPECT_GT(a.state().p.f.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(a.state().p.f == b.state().p.f);
  EXPECT_TRUE(a.state().p.drho2d == b.state().p.drho2d);
}

TEST(Composition, CheckEffectListErrors) {
  EXPECT_EQ(check_effect_list({"continuity", "equation_of_state", "pressure_force"}), "");
  EXPECT_EQ(check_effect_list({}), "");
  const std::string unknown = check_effect_list({"continuity", "warp_drive"});
  EXPECT_NE(unknown.find("unknown"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("warp_drive"), std::string::npos) << unknown;
  const std::string dup = check_effect_list({"wall_stiffness", "wall_bending", "wall_stiffness"});
  EXPECT_NE(dup.find("twice"), std::string::npos) << dup;
  EXPECT_NE(dup.find("wall_stiffness"), std::string::npos) << dup;
  const std::string dep = check_effect_list({"continuity", "pressure_force"});
  EXPECT_NE(dep.find("pressure_force"), std::string::npos) << dep;
  EXPECT_NE(dep.find("equation_of_state"), std::string::npos) << dep;
  // Dependencies are transitive through the list: EOS needs continuity.
  const std::string dep2 = check_effect_list({"equation_of_state", "pressure_force"});
  EXPECT_NE(dep2.find("continuity"), std::string::npos) << dep2;
  // Order does not matter for dependencies.
  EXPECT_EQ(check_effect_list({"pressure_force", "equation_of_state", "continuity"}), "");
  // The two drying readings exclude each other.
  EXPECT_NE(check_effect_list({"continuity", "equation_of_state", "osmotic_mass_transfer", "moisture_removal"}), "");
  // Every registered effect is accepted together with its declared dependencies.
  for (const auto& info : effect_registry()) {
    std::vector<std::string> list = info.requires_;
    for (const auto& d : info.requires_)
      for (const auto& dd : find_effect(d)->requires_)
        if (std::find(list.begin(), list.end(), dd) == list.end()) list.push_back(dd);
    list.push_back(info.name);
    EXPECT_EQ(check_effect_list(list), "") << info.name;
  }
}

TEST(Composition, SmoothingLengthOnASetUpState) {
  // build_state describes the set-up hexagons, so smoothing_length (h = D/D_setup
  // h0) on the state it returns must keep h = h0. A state that leaves D_setup
  // unset gives h = inf and silently switches every SPH sum off (W(r, inf) = 0).
  Layout lay;
  lay.per_side = 6;
  State s = build_state(test::apple(), lay);
  Simulation sim(std::move(s), {"smoothing_length"});
  sim.compute_rates(2e-9);
  EXPECT_NEAR(sim.state().h, sim.state().c.h0, 1e-12 * sim.state().c.h0)
      << "build_state leaves D_setup = " << sim.state().D_setup;
}

// The cell-list search in one sweep for every family must find exactly the
// pairs a brute-force search over all pairs finds (cut-off plus the skin), in
// ascending order, and owners() must be the particles with partners.
TEST(Neighbours, EveryFamilyMatchesABruteForceSearch) {
  State s = test::make_state(test::apple(), 6, {2, 1});
  test::perturb(s, 11, 0.1 * s.c.x0, 0.0);
  const double skin_factor = 0.3;
  Simulation sim(s, {"continuity", "equation_of_state", "pressure_force", "wall_stiffness", "wall_fluid_repulsion",
                     "wall_fluid_attraction", "wall_wall_repulsion", "cell_cell_repulsion", "pectin"},
                 skin_factor);
  const State& st = sim.state();
  const Neighbours& nb = sim.neighbours();
  const int n = st.p.size();
  for (Family f : {Family::FluidFluid, Family::FluidWall, Family::WallFluid, Family::WallWall, Family::CellCell}) {
    ASSERT_TRUE(nb.has(f)) << static_cast<int>(f);
    double cut = nb.cutoff(f);
    if (f == Family::FluidFluid) cut = std::max(cut, 2.0 * st.h);
    cut += skin_factor * st.c.h0;
    std::vector<int> owners;
    long pairs = 0;
    for (int i = 0; i < n; ++i) {
      std::vector<int> want;
      for (int j = 0; j < n; ++j) {
        if (i == j || (st.p.x.col(i) - st.p.x.col(j)).norm() >= cut) continue;
        const bool same = st.p.cell[i] == st.p.cell[j], fi = st.p.is_fluid(i), fj = st.p.is_fluid(j);
        bool in = false;
        switch (f) {
          case Family::FluidFluid: in = same && fi && fj; break;
          case Family::FluidWall: in = same && fi && !fj; break;
          case Family::WallFluid: in = same && !fi && fj; break;
          case Family::WallWall: {
            const int w = st.cells[st.p.cell[i]].wall_count;
            const int d = std::abs(i - j);
            in = same && !fi && !fj && std::min(d, w - d) >= 2;
            break;
          }
          case Family::CellCell: in = !same && !fi && !fj; break;
          default: break;
        }
        if (in) want.push_back(j);
      }
      const std::vector<int> got(nb.begin(f, i), nb.end(f, i));
      EXPECT_EQ(got, want) << "family " << static_cast<int>(f) << ", particle " << i;
      if (!want.empty()) owners.push_back(i);
      pairs += static_cast<long>(want.size());
    }
    // Non-bonded wall pairs come within range only when a wall folds.
    if (f != Family::WallWall) {
      EXPECT_GT(pairs, 0) << static_cast<int>(f);
    }
    EXPECT_EQ(nb.owners(f), owners) << static_cast<int>(f);
  }
}

}  // namespace
}  // namespace drycell
