// Tissues: the honeycomb layout, pore rules, tissue polygons, and a dried
// dense tissue in which no cell ever enters another.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "helpers.hpp"
#include "driver/run.hpp"
#include "model/measure.hpp"
#include "model/monitors.hpp"
#include "model/normalise.hpp"
#include "model/neighbours.hpp"

using namespace drycell;
using namespace drycell::test;

namespace {

Layout paper_layout() {
  Layout lay;
  lay.per_side = 6;
  lay.row_counts = {6, 5, 6, 5, 6, 5, 6};
  return lay;
}

}  // namespace

TEST(Honeycomb, ThirtyNineCellsAndTheirNeighbours) {
  const Layout lay = paper_layout();
  const double side = 0.5 * apple().D0, gap = apple().Tp;
  EXPECT_EQ(honeycomb_centres(lay, side, gap).size(), 39u);
  // Pairs: along rows 4 x 5 + 3 x 4 = 32; between rows each 5-cell row has
  // 2 neighbours per cell below and above: 3 x 5 x 4 = 60. Total 92.
  const auto pairs = honeycomb_neighbours(lay, side, gap);
  EXPECT_EQ(pairs.size(), 92u);
  // Slot 14 (row 2, 4th cell) touches 13, 15 (same row), 8, 9 (row 1), 19, 20 (row 3).
  std::set<int> n14;
  for (auto [a, b] : pairs) {
    if (a == 14) n14.insert(b);
    if (b == 14) n14.insert(a);
  }
  EXPECT_EQ(n14, (std::set<int>{8, 9, 13, 15, 19, 20}));
  const auto interior = honeycomb_interior(lay, side, gap);
  EXPECT_EQ(std::count(interior.begin(), interior.end(), true), 17);
  EXPECT_FALSE(interior[0]);
  EXPECT_FALSE(interior[6]);
  EXPECT_TRUE(interior[7]);
}

// The neighbour search looks only at the rows next to a slot (linear, so
// `check` stays fast at any row count); it must find exactly the pairs the
// search over all pairs of slots finds, in the same order (the pectin bonds
// are built from it and summed in that order).
TEST(Honeycomb, RowSearchEqualsTheSearchOverAllPairs) {
  const double side = 75e-6, gap = 8e-6, dx = std::sqrt(3.0) * side + gap;
  for (const std::vector<int>& pattern : std::vector<std::vector<int>>{{6, 5}, {4, 3}, {3}, {2, 4, 1}, {1}, {5, 5}}) {
    for (int rows = 1; rows <= 9; ++rows) {
      Layout lay;
      lay.row_counts.clear();
      for (int r = 0; r < rows; ++r) lay.row_counts.push_back(pattern[r % pattern.size()]);
      const auto cs = honeycomb_centres(lay, side, gap);
      std::vector<std::pair<int, int>> all;
      for (size_t a = 0; a < cs.size(); ++a)
        for (size_t b = a + 1; b < cs.size(); ++b)
          if (std::abs((cs[a] - cs[b]).norm() - dx) < 1e-6 * dx) all.emplace_back(a, b);
      EXPECT_EQ(honeycomb_neighbours(lay, side, gap), all) << "pattern of " << pattern.size() << ", rows " << rows;
    }
  }
}

TEST(Honeycomb, PoreRules) {
  Layout lay = paper_layout();
  const double side = 0.5 * apple().D0, gap = apple().Tp;
  lay.removed = {8, 12, 15, 19, 23, 26, 30};  // the 20 % layout of the case library
  EXPECT_EQ(check_pores(lay, side, gap), "");
  lay.removed = {0};
  EXPECT_NE(check_pores(lay, side, gap).find("boundary"), std::string::npos);
  lay.removed = {13, 14};
  EXPECT_NE(check_pores(lay, side, gap).find("touch"), std::string::npos);
  lay.removed = {99};
  EXPECT_NE(check_pores(lay, side, gap).find("does not exist"), std::string::npos);
}

TEST(Honeycomb, EveryLibraryPoreLayoutIsValid) {
  for (const char* v : {"porous05", "porous10", "porous15", "porous20"})
    for (const char* m : {"apple", "grape"}) {
      const Scene sc = load_scene(source_path(std::string("cases/tissue/") + m + "_" + v + "_quick.toml"));
      EXPECT_EQ(check_pores(sc.layout, 0.5 * sc.material.D0, sc.material.Tp), "") << m << " " << v;
    }
}

TEST(TissuePolygons, PectinPoresAndPorosityAtSetUp) {
  Layout lay = paper_layout();
  lay.removed = {8, 12, 15, 19, 23, 26, 30};
  State s = build_state(apple(), lay);
  EXPECT_EQ(s.cells.size(), 32u);
  EXPECT_EQ(s.pores.size(), 7u);
  // Every pectin bond joins two different cells at exactly T_p.
  ASSERT_FALSE(s.pectin.empty());
  for (const auto& b : s.pectin) {
    EXPECT_NE(s.p.cell[b.k], s.p.cell[b.m]);
    EXPECT_NEAR(b.rest, apple().Tp, 1e-9 * apple().Tp);
  }
  Neighbours nb;
  nb.configure(NeighbourRequest{}, s.c.h0);
  nb.build(s);
  const SystemMetrics m = measure(s, nb, false);
  // Seven removed hexagons of area 3 sqrt(3)/2 side^2 plus their share of the
  // pectin gaps, over the tissue outline: 20.4 % at set-up (the paper: "about 20 %").
  EXPECT_NEAR(m.porosity, 0.204, 0.005);
  ASSERT_EQ(m.pores.size(), 7u);
  for (const auto& p : m.pores) EXPECT_GT(p.A, 1.46e-8);  // at least the removed hexagon
  double cells = 0;
  for (const auto& c : m.cells) cells += c.shape.A;
  EXPECT_LT(cells + 7 * 1.46e-8, m.tissue_area);  // cells and pores fit inside the outline
}

// A small dense tissue (8 cells, 6 wall particles a side) dried to X/X0 = 0.4: the guard that
// tests every wall particle against every other cell never fires, and the
// final state has no wall particle inside another cell.
TEST(TissueRun, DriedDenseTissueCellsNeverInterpenetrate) {
  namespace fs = std::filesystem;
  Scene sc = load_scene(source_path("cases/turgor/tissue/apple_mini_turgor_quick.toml"));
  sc.layout.removed.clear();
  sc.layout.row_counts = {3, 2, 3};  // 8 cells: every cell touches others (some 45 s on a busy machine)
  sc.states = {1.0, 0.4};
  sc.name = "apple_mini_dense_test";
  const fs::path dir = test::fresh_temp_dir("drycell_tissue_test");
  const SweepResult res = test::run_scene_in(sc, dir);
  ASSERT_EQ(res.states.size(), 2u);
  for (const auto& st : res.states) {
    EXPECT_NE(st.result.stop_reason, "unstable") << st.result.diag.message;
    EXPECT_TRUE(st.result.equilibrium) << "X/X0 " << st.result.x_nominal << ": " << st.result.stop_reason;
  }
  EXPECT_LT(res.states[1].all.A, 0.95);  // it did dry
  // Read the final snapshot back and test every wall particle against every other cell.
  std::ifstream in((dir / "state_0.40" / "final.xyz").string());
  ASSERT_TRUE(in.good());
  int n;
  std::string header;
  in >> n;
  std::getline(in, header);
  std::getline(in, header);
  std::vector<std::vector<Eigen::Vector2d>> walls;
  for (int i = 0; i < n; ++i) {
    std::string kind;
    double x, y, z, vx, vy, p, rho, m;
    int cell;
    in >> kind >> x >> y >> z >> cell >> vx >> vy >> p >> rho >> m;
    if (kind != "W") continue;
    if (cell >= static_cast<int>(walls.size())) walls.resize(cell + 1);
    walls[cell].emplace_back(x, y);
  }
  // The snapshot was read to its end, and every cell's ring is in it: a
  // changed column layout cannot leave nothing to test.
  ASSERT_FALSE(in.fail()) << "final.xyz did not parse as kind x y z cell vx vy p rho m";
  ASSERT_EQ(walls.size(), res.states[1].result.final.cells.size());
  for (size_t c = 0; c < walls.size(); ++c) ASSERT_GE(walls[c].size(), 12u) << "cell " << c;
  int inside = 0;
  for (size_t a = 0; a < walls.size(); ++a)
    for (size_t b = 0; b < walls.size(); ++b)
      if (a != b)
        for (const auto& q : walls[a]) inside += point_in_polygon(q, walls[b]) ? 1 : 0;
  EXPECT_EQ(inside, 0);
  fs::remove_all(dir);
}

// D18: the LJ gaps are fixed at set-up (r0 = x0 wall-fluid and wall-wall,
// T_p cell-cell), and wall-wall repulsion skips a wall particle's two ring
// neighbours (the wall spring bonds them) though they lie within its range.
TEST(LjGaps, FixedAtSetUpAndWallWallSkipsBondedNeighbours) {
  const State s = make_state(apple(), 6, {2});
  EXPECT_DOUBLE_EQ(s.c.r0_wf, s.c.x0);
  EXPECT_DOUBLE_EQ(s.c.r0_ww, s.c.x0);
  EXPECT_DOUBLE_EQ(s.c.r0_cc, s.mat.Tp);
  NeighbourRequest req;
  req.want(Family::WallWall, s.c.r0_ww);
  req.want(Family::CellCell, s.c.r0_cc);
  Neighbours nb;
  nb.configure(req, 0.5 * s.c.x0);
  nb.build(s);
  int bonded_in_range = 0, cross_cell = 0;
  for (const Cell& c : s.cells)
    for (int e = 0; e < c.wall_count; ++e) {
      const int k = c.wall(e);
      const std::set<int> partners(nb.begin(Family::WallWall, k), nb.end(Family::WallWall, k));
      for (int l : partners) {
        ASSERT_EQ(s.p.cell[l], s.p.cell[k]);
        const int d = std::abs(l - k);
        EXPECT_GE(std::min(d, c.wall_count - d), 2) << "wall " << k << " lists its ring neighbour " << l;
      }
      for (int bonded : {c.wall(e - 1), c.wall(e + 1)})
        if ((s.p.x.col(bonded) - s.p.x.col(k)).norm() <= s.c.r0_ww + 0.5 * s.c.x0) {  // the list's reach
          ++bonded_in_range;
          EXPECT_EQ(partners.count(bonded), 0u) << "wall " << k << " repels its bonded neighbour " << bonded;
        }
      for (const int* m = nb.begin(Family::CellCell, k); m != nb.end(Family::CellCell, k); ++m) {
        ASSERT_NE(s.p.cell[*m], s.p.cell[k]);
        ++cross_cell;
      }
    }
  EXPECT_GT(bonded_in_range, 0) << "no bonded neighbour within r0_ww: the exclusion is untested";
  EXPECT_GT(cross_cell, 0) << "the two cells' facing walls found no cell-cell partner";
}

namespace drycell {
namespace {
// With no interior cell the interior mean is undefined (NaN in sweep.csv and
// the figures), not 0, which reads as total collapse.
TEST(Normalise, NoInteriorCellIsNaNNotZero) {
  State s = test::make_state(test::apple(), 4, {2});
  for (Cell& c : s.cells) c.on_boundary = true;
  Neighbours nb;
  const SystemMetrics m = measure(s, nb, false);
  const Normalised in = normalise(m, m, s, true), all = normalise(m, m, s, false);
  EXPECT_EQ(in.n_cells, 0);
  for (double v : {in.A, in.D, in.P, in.R, in.EL, in.C, in.x_measured}) EXPECT_TRUE(std::isnan(v)) << v;
  EXPECT_EQ(all.n_cells, 2);
  EXPECT_DOUBLE_EQ(all.A, 1.0);
  EXPECT_DOUBLE_EQ(all.x_measured, 1.0);
}
}  // namespace
}  // namespace drycell
