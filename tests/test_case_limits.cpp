// Ranges, sizes and paths (issue 16): integers are range-checked before any
// narrowing to int, bands must be finite, a cell must hold fluid, an effect
// list must not be empty, a case too large for the machine is refused by its
// size estimate before anything is built, and a bad material path blames the
// case file's `case.material` key. Each defect once got past the loader.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "case_text.hpp"
#include "helpers.hpp"

namespace drycell {
namespace {
namespace fs = std::filesystem;
using test::edit;
using test::set_line;

class CaseLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("drycell_case_limits_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "materials");
    fs::create_directories(dir_ / "cases");
    test::write_text(dir_ / "materials" / "apple.toml", test::read_text(test::source_path("cases/materials/apple.toml")));
    cell_ = test::turgor_case_text(test::source_path("cases/turgor/single_cell/apple_fresh_turgor_coarse.toml"));
    tissue_ = test::turgor_case_text(test::source_path("cases/turgor/tissue/apple_mini_turgor_quick.toml"));
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_case(const std::string& text) {
    const fs::path p = dir_ / "cases" / "case.toml";
    test::write_text(p, text);
    return p;
  }

  // The loader's error for `text` (the test fails if it loads).
  CaseError error_of(const std::string& text, LoadOptions opt = {}) {
    const fs::path p = write_case(text);
    try {
      load_scene(p.string(), opt);
    } catch (const CaseError& e) {
      EXPECT_EQ(fs::weakly_canonical(e.file), fs::weakly_canonical(p)) << e.what();
      EXPECT_EQ(e.what().find('\n'), std::string::npos) << e.what();
      return e;
    }
    ADD_FAILURE() << "loaded, but must not:\n" << text;
    return {};
  }

  void expect(const std::string& text, const std::string& key, const std::string& reason_part) {
    const CaseError e = error_of(text);
    EXPECT_EQ(e.key, key) << e.what();
    EXPECT_NE(e.reason.find(reason_part), std::string::npos) << e.what();
  }

  fs::path dir_;
  std::string cell_, tissue_;
};

TEST_F(CaseLimits, TheUneditedCopiesLoad) {
  // The edits below are the only faults.
  EXPECT_EQ(load_scene(write_case(cell_).string()).name, "apple_fresh_turgor_coarse");
  EXPECT_EQ(load_scene(write_case(tissue_).string()).layout.removed, std::vector<int>{8});
}

// 2^31 passed `check` and then segfaulted in `run`; 2^32 + 8 ran as 8.
TEST_F(CaseLimits, WallParticlesPerSideOutsideItsRange) {
  for (const char* v : {"2147483648", "4294967304", "-6", "1"})
    expect(set_line(cell_, "wall_particles_per_side", std::string("wall_particles_per_side = ") + v),
           "geometry.wall_particles_per_side", "[2, 100000]");
}

// A small unphysical value is shown as written, not rounded to "0.000000".
TEST_F(CaseLimits, TinyNegativeValueIsShownAsWritten) {
  expect(set_line(tissue_, "relaxation_time", "relaxation_time = -1e-12"), "run.relaxation_time", "got -1e-12");
}

TEST_F(CaseLimits, TissueIntegersDoNotWrap) {
  expect(set_line(tissue_, "removed_cells", "removed_cells = [4294967304]"), "geometry.removed_cells", "[0, ");
  expect(set_line(tissue_, "removed_cells", "removed_cells = [-1]"), "geometry.removed_cells", "got -1");
  expect(set_line(tissue_, "cells_per_row", "cells_per_row = [4294967300, 3]"), "geometry.cells_per_row",
         "[1, 100000]");
  expect(set_line(tissue_, "cells_per_row", "cells_per_row = [0, 3]"), "geometry.cells_per_row", "got 0");
  expect(set_line(tissue_, "rows", "rows = 2000000000"), "geometry.rows", "[1, 1000000]");
  expect(set_line(tissue_, "rows", "rows = 2e9"), "geometry.rows", "integer");
  // A removed cell beyond the tissue (but within int) is the pore check's.
  expect(set_line(tissue_, "removed_cells", "removed_cells = [2147483647]"), "geometry.removed_cells",
         "does not exist");
}

TEST_F(CaseLimits, RunIntegersDoNotWrap) {
  expect(set_line(cell_, "windows", "windows = 4294967304"), "run.equilibrium.windows", "[1, 1000]");
  expect(set_line(cell_, "windows", "windows = 0"), "run.equilibrium.windows", "[1, 1000]");
  expect(set_line(cell_, "max_steps", "max_steps = -400000"), "run.max_steps", "[1, 1000000000000]");
  expect(set_line(cell_, "max_steps", "max_steps = 9223372036854775807"), "run.max_steps", "[1, 1000000000000]");
  expect(set_line(cell_, "check_interval", "check_interval = 0"), "run.check_interval", "[1, ");
  expect(edit(cell_, "[run]\n", "[run]\ncheckpoint_interval = -1\n"), "run.checkpoint_interval", "[0, ");
}

// Single numbers refused inf; the bands did not.
TEST_F(CaseLimits, BandsMustBeFinite) {
  for (const char* band : {"rho_band = [0.8, inf]", "rho_band = [nan, 1.25]", "height_band = [0.5, inf]",
                           "height_band = [-inf, 2.0]"}) {
    const std::string key = std::string(band).substr(0, std::string(band).find(' '));
    expect(edit(cell_, "[effects]", std::string("[run.stability]\n") + band + "\n\n[effects]"),
           "run.stability." + key, "finite");
  }
  expect(set_line(cell_, "states", "states = [1.0, nan]"), "drying.states", "finite");
}

// fluid_wall_gap = 8 left a cell without fluid and reported X/X0 = NaN at "equilibrium".
TEST_F(CaseLimits, ACellMustHoldFluid) {
  expect(set_line(cell_, "fluid_wall_gap", "fluid_wall_gap = 8"), "geometry.fluid_wall_gap", "no fluid");
  expect(set_line(tissue_, "fluid_wall_gap", "fluid_wall_gap = 5.2"), "geometry.fluid_wall_gap", "5.19");
  // Just inside the bound (k sqrt 3 / 2 = 5.196 x0 at 6 a side): one lattice point, loads and builds.
  const Scene sc = load_scene(write_case(set_line(cell_, "fluid_wall_gap", "fluid_wall_gap = 5.19")).string());
  const State s = scene_start_state(sc);
  EXPECT_GE(s.n_fluid(), 1);
}

// An empty list ran nothing and reported "equilibrium" with exit 0.
TEST_F(CaseLimits, EffectListMustNotBeEmpty) {
  const std::string text = cell_.substr(0, cell_.find("[effects]")) + "[effects]\nlist = []\n";
  expect(text, "effects.list", "at least one effect");
}

// "." and "" named the case's folder as the file; a directory or /dev/zero read as empty.
TEST_F(CaseLimits, MaterialPathMustNameAFile) {
  const std::string mat = "material = \"../materials/apple.toml\"";
  expect(edit(cell_, mat, "material = \".\""), "case.material", "directory");
  expect(edit(cell_, mat, "material = \"\""), "case.material", "must name a material file");
  expect(edit(cell_, mat, "material = \"../materials\""), "case.material", "directory");
  expect(edit(cell_, mat, "material = \"/dev/zero\""), "case.material", "not a regular file");
}

TEST_F(CaseLimits, CaseFileMustBeAFile) {
  for (const std::string& p : {dir_.string(), std::string("/dev/zero")}) {
    try {
      load_scene(p);
      ADD_FAILURE() << p << " loaded";
    } catch (const CaseError& e) {
      EXPECT_EQ(e.file, p);
      EXPECT_NE(e.reason.find(p == "/dev/zero" ? "not a regular file" : "directory"), std::string::npos) << e.what();
    }
  }
}

// rows = 100000 took minutes in `check`; 1,000,000 wall particles a side grew
// until memory ran out. The estimate refuses both before anything is built.
TEST_F(CaseLimits, TooLargeIsRefusedWithTheEstimate) {
  const CaseError rows = error_of(set_line(tissue_, "rows", "rows = 100000"));
  EXPECT_EQ(rows.key, "geometry.rows") << rows.what();
  EXPECT_NE(rows.reason.find("estimated 3.5e+05 cells"), std::string::npos) << rows.what();
  EXPECT_NE(rows.reason.find("--allow-large"), std::string::npos) << rows.what();
  const CaseError side = error_of(set_line(cell_, "wall_particles_per_side", "wall_particles_per_side = 100000"));
  EXPECT_EQ(side.key, "geometry.wall_particles_per_side") << side.what();
  EXPECT_NE(side.reason.find("2^31"), std::string::npos) << side.what();
}

TEST_F(CaseLimits, AllowLargeLiftsTheMemoryLimitOnly) {
  const std::string big = set_line(tissue_, "rows", "rows = 20000");  // 70,000 cells: ~7 million particles
  EXPECT_NE(error_of(big).reason.find("MiB limit"), std::string::npos);
  LoadOptions large;
  large.allow_large = true;
  const Scene sc = load_scene(write_case(big).string(), large);
  EXPECT_GT(sc.size.bytes, kDefaultMemoryLimit);
  EXPECT_EQ(sc.layout.row_counts.size(), 20000u);
  // Past 2^31 particles the int indices would overflow: refused even so.
  const CaseError huge = error_of(set_line(tissue_, "rows", "rows = 1000000"), large);
  EXPECT_NE(huge.reason.find("2^31"), std::string::npos) << huge.what();
}

TEST_F(CaseLimits, TheEstimateMatchesTheSetUp) {
  // Within 15 % of the particles build_state makes (the fluid lattice's edge is rounded).
  // The neighbour-list entries are an upper bound on the set-up's lists (the
  // estimate gives every particle a full disc of fluid partners; walls and
  // particles near them have fewer): measured 1.5x at 16 a side, 2.0-2.1x at
  // 6-8 a side, where more of the fluid lies near a wall.
  for (const char* c : {"cases/turgor/single_cell/apple_fresh_turgor_coarse.toml", "cases/turgor/tissue/apple_mini_turgor_quick.toml",
                        "cases/turgor/tissue/apple_dense_turgor_paper.toml", "cases/turgor/single_cell/apple_fresh_turgor_paper.toml",
                        "cases/tissue/apple_dense_paper.toml", "cases/tissue/grape_porous20_quick.toml"}) {
    const Scene sc = load_scene(test::source_path(c));
    const State s = scene_start_state(sc);
    EXPECT_NEAR(sc.size.particles / s.p.size(), 1.0, 0.15) << c;
    EXPECT_EQ(sc.size.cells, static_cast<double>(s.cells.size())) << c;
    Simulation sim(s, sweep_plan(sc).effects_fresh);
    sim.refresh_neighbours();
    const double entries = static_cast<double>(sim.neighbours().entries());
    EXPECT_GE(sc.size.pairs, entries) << c;
    EXPECT_LE(sc.size.pairs, 2.5 * entries) << c;
  }
}

// The CLI on the defects that crashed or hung: exit 2, one line naming the file.
TEST_F(CaseLimits, CliRefusesWithOneLine) {
  for (const std::string& text : {set_line(cell_, "wall_particles_per_side", "wall_particles_per_side = 2147483648"),
                                  set_line(tissue_, "rows", "rows = 2000000000"),
                                  set_line(tissue_, "rows", "rows = 100000")}) {
    const fs::path p = write_case(text);
    for (const char* cmd : {"check", "run"}) {
      const fs::path err = dir_ / "stderr.txt";
      std::string line = std::string("'") + DRYCELL_BINARY + "' " + cmd + " '" + p.string() + "'";
      if (std::string(cmd) == "run") line += " --quiet --out '" + (dir_ / "out").string() + "'";
      line += " > /dev/null 2> '" + err.string() + "'";
      const int st = std::system(line.c_str());
      ASSERT_TRUE(WIFEXITED(st)) << line;
      EXPECT_EQ(WEXITSTATUS(st), 2) << line;
      const std::string out = test::read_text(err);
      EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
      EXPECT_NE(out.find(p.string() + ": geometry."), std::string::npos) << out;
    }
  }
}

}  // namespace
}  // namespace drycell
