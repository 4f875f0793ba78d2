// Step twins (validation/step_twins.hpp): a listed case once more at another
// dt_factor, the noise measure of a claim on a single cell (which has no cell
// scatter). The twin's case file differs from its case in name, material path
// and step only; the checks take it as noise, never as one more case; a
// grape-against-apple comparison that moves with the step by more than it
// differs is INCONCLUSIVE, one that holds beyond that move keeps its verdict.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "helpers.hpp"
#include "io/atomic_file.hpp"
#include "io/scene.hpp"
#include "synthetic_runs.hpp"
#include "validation/profile.hpp"
#include "validation/reference.hpp"
#include "validation/step_twins.hpp"

namespace drycell {
namespace {
namespace fs = std::filesystem;
using namespace validation;

// An apple or grape single cell swept 1.0, 0.8 with the given A/A0 at 0.8.
CaseRun single_cell(const std::string& mat, double A08) {
  CaseRun c;
  c.name = mat + "_x08_quick";
  c.material = mat, c.scene = "single_cell", c.variant = "x08", c.resolution = "quick";
  c.reading = "prescribed_moisture";
  c.removed_cells = 0, c.per_side = 8, c.dt_factor = 0.8;
  c.expected_states = 2;
  c.states = {test::synthetic_row(1.0, 1.0), test::synthetic_row(0.8, A08)};
  return c;
}

CaseRun twin_of(const CaseRun& c, double A08) {
  CaseRun t = single_cell(c.material, A08);
  t.name = step_twin_name(c.name, 0.6);
  t.dt_factor = 0.6;
  t.step_twin_of = c.name;
  return t;
}

// The library's reading judged (a CheckConfig's own default is the other).
CheckConfig prescribed() {
  CheckConfig cfg;
  cfg.judged_reading = "prescribed_moisture";
  return cfg;
}

// Claim 4's row for the single cells (its verdict and text).
CheckResult claim4(const std::vector<CaseRun>& runs) {
  static const Reference ref = load_reference(test::source_path("reference_data"));
  for (const auto& c : run_checks(runs, ref, prescribed()))
    if (c.group == "claim" && c.check.find("Grape cells and pores shrink more") != std::string::npos) {
      return c;
    }
  return {};
}

std::string profile_error(const std::string& noise) {
  const fs::path dir = test::fresh_temp_dir("drycell_step_twin_profile");
  fs::create_directories(dir);
  std::ofstream(dir / "p.toml") << "[cases]\nlist = [\"cases/single_cell/apple_x08_coarse.toml\"]\n" << noise;
  try {
    load_profile((dir / "p.toml").string(), DRYCELL_SOURCE_DIR, "p");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(StepTwins, TheMarginTakesTheStepSpreadWhenItIsTheLargest) {
  const Margin m = noise_margin(0.001, 0.001, 0.002, 0.005);
  EXPECT_DOUBLE_EQ(m.step, 0.005);
  EXPECT_DOUBLE_EQ(m.value, 0.005);
  EXPECT_EQ(judge(0.004, m), "INCONCLUSIVE");
  EXPECT_EQ(judge(-0.006, m), "FAIL");
  EXPECT_DOUBLE_EQ(noise_margin(0.001, 0.001, 0.004).value, 0.004);  // no twin: as before
}

// The quick profile's own numbers (2026-12-25, program 6133395): apple 0.80686,
// grape 0.81068 at 0.8 with dt_factor 0.8 (grape shrinks less: against claim 4).
TEST(StepTwins, AComparisonThatMovesWithTheStepDecidesNothing) {
  const CaseRun apple = single_cell("apple", 0.80686), grape = single_cell("grape", 0.81068);
  const std::vector<CaseRun> bare = {apple, grape};
  CheckResult r = claim4(bare);
  // Without twins nothing measures a single cell's noise: no verdict (it was
  // FAIL against a margin of 0).
  EXPECT_EQ(r.verdict, "INCONCLUSIVE") << r.measured;
  EXPECT_NE(r.measured.find("no noise measured: INCONCLUSIVE"), std::string::npos) << r.measured;
  // Twins at dt_factor 0.6 that reverse the difference: the step moves it by 5.8e-3.
  std::vector<CaseRun> runs = {apple, grape, twin_of(apple, 0.8130), twin_of(grape, 0.8110)};
  r = claim4(runs);
  EXPECT_EQ(r.verdict, "INCONCLUSIVE") << r.measured;
  // The quick profile's measured twins (apple 0.80684, grape 0.81416): the
  // difference moves by 3.5e-3, less than its 3.8e-3: still FAIL.
  runs = {apple, grape, twin_of(apple, 0.80684), twin_of(grape, 0.81416)};
  r = claim4(runs);
  EXPECT_EQ(r.verdict, "FAIL") << r.measured;
  EXPECT_NE(r.measured.find("margin 0.0035"), std::string::npos) << r.measured;
  // Grape shrinking more beyond the move: PASS.
  runs = {single_cell("apple", 0.8069), single_cell("grape", 0.7950), twin_of(apple, 0.8068),
          twin_of(grape, 0.7960)};
  EXPECT_EQ(claim4(runs).verdict, "PASS");
  // One side's twin only: that side's own move is the margin.
  runs = {apple, grape, twin_of(grape, 0.8160)};
  EXPECT_EQ(claim4(runs).verdict, "INCONCLUSIVE");
}

// A twin is not a case of its own: it adds no comparison to a claim, and its
// health is checked as any run's.
TEST(StepTwins, ATwinIsNoiseNotAnotherCase) {
  const CaseRun apple = single_cell("apple", 0.80686), grape = single_cell("grape", 0.81068);
  const std::vector<CaseRun> runs = {apple, grape, twin_of(apple, 0.80684), twin_of(grape, 0.81416)};
  const CheckResult r = claim4(runs);
  ASSERT_NE(r.measured.find("single x08"), std::string::npos) << r.measured;
  EXPECT_EQ(r.verdict, "FAIL") << r.measured;
  EXPECT_EQ(r.measured.find("single x08", r.measured.find("single x08") + 1), std::string::npos) << r.measured;
  static const Reference ref = load_reference(test::source_path("reference_data"));
  bool twin_moisture = false;
  for (const auto& c : run_checks(runs, ref, prescribed()))
    twin_moisture = twin_moisture || (c.group == "moisture" && c.subject.find("apple_x08_quick_dt0p6") != std::string::npos &&
                                      c.case_name == "apple_x08_quick_dt0p6 (step twin of apple_x08_quick)");
  EXPECT_TRUE(twin_moisture);
}

// Claims 2, 6 and 7 on tissues whose cell and pore scatter is not known (one
// resolution, no twin): nothing measures their noise, so no verdict.
TEST(StepTwins, TissueClaimsWithNoNoiseMeasuredAreInconclusive) {
  static const Reference ref = load_reference(test::source_path("reference_data"));
  auto row = [&](const std::vector<CaseRun>& runs, const std::string& claim, const std::string& subject) {
    for (const auto& c : run_checks(runs, ref, CheckConfig{}))
      if (c.group == "claim" && c.check.find(claim) != std::string::npos && c.subject.find(subject) != std::string::npos)
        return c;
    return CheckResult{};
  };
  auto runs = test::synthetic_healthy();  // a stated scatter: decided
  EXPECT_EQ(row(runs, "Pores shrink during drying", "apple").verdict, "PASS");
  EXPECT_EQ(row(runs, "A D P fall during drying", "apple").verdict, "PASS");
  EXPECT_EQ(row(runs, "Perimeter trends are hardly affected", "apple").verdict, "FAIL");  // P/P0 0.81 to 0.85
  for (auto& c : runs)
    for (auto& st : c.states) st.cell_norm.clear(), st.pore_A_norm_each.clear();
  for (const char* claim : {"Pores shrink during drying", "A D P fall during drying", "Perimeter trends are hardly affected"}) {
    const CheckResult r = row(runs, claim, "apple");
    EXPECT_EQ(r.verdict, "INCONCLUSIVE") << claim << ": " << r.measured;
    EXPECT_NE(r.measured.find("no noise measured"), std::string::npos) << claim << ": " << r.measured;
  }
}

// A twin's run folder sits beside its case's; another profile's stability map
// reads those folders and must not take a twin for one more sweep.
TEST(StepTwins, ATwinCaseFileIsKnownByItsFolder) {
  EXPECT_TRUE(is_step_twin_case("/r/runs/validation/quick/step_twin_cases/apple_dense_quick_dt0p6.toml"));
  EXPECT_FALSE(is_step_twin_case("/r/cases/tissue/apple_dense_quick.toml"));
  EXPECT_FALSE(is_step_twin_case(""));
}

TEST(StepTwins, TheTwinsCaseFileDiffersInNameMaterialAndStepOnly) {
  Profile p;
  p.step_twins = {"cases/single_cell/apple_x08_coarse.toml"};
  p.step_twin_dt_factor = 0.6;
  const fs::path dir = test::fresh_temp_dir("drycell_step_twin_cases") / kStepTwinCases;
  const auto twins = write_step_twins(p, DRYCELL_SOURCE_DIR, dir.string());
  ASSERT_EQ(twins.size(), 1u);
  EXPECT_EQ(twins[0].step_twin_of, "apple_x08_coarse");
  EXPECT_TRUE(is_step_twin_case(twins[0].case_file));
  const fs::path file = dir / "apple_x08_coarse_dt0p6.toml";
  ASSERT_TRUE(fs::exists(file));
  const Scene base = load_scene(test::source_path("cases/single_cell/apple_x08_coarse.toml"));
  const Scene twin = load_scene(file.string());
  EXPECT_EQ(twin.name, "apple_x08_coarse_dt0p6");
  EXPECT_DOUBLE_EQ(twin.run.dt_factor, 0.6);
  EXPECT_EQ(fs::canonical(twin.material_file), fs::canonical(base.material_file));
  EXPECT_EQ(twin.states, base.states);
  EXPECT_EQ(twin.layout.per_side, base.layout.per_side);
  // The same text but for the three lines.
  const std::string a = read_file(test::source_path("cases/single_cell/apple_x08_coarse.toml")), b = read_file(file.string());
  int differ = 0;
  std::istringstream ia(a), ib(b);
  for (std::string la, lb; std::getline(ia, la) && std::getline(ib, lb);) differ += la != lb;
  EXPECT_EQ(differ, 3);
  // A twin at the case's own step would measure nothing.
  p.step_twin_dt_factor = 0.8;
  try {
    write_step_twins(p, DRYCELL_SOURCE_DIR, dir.string());
    ADD_FAILURE() << "no error";
  } catch (const CaseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("apple_x08_coarse.toml"), std::string::npos) << m;
    EXPECT_NE(m.find("run.dt_factor"), std::string::npos) << m;
  }
}

TEST(StepTwins, AProfileTwinsOnlyItsOwnCasesAtAStatedStep) {
  EXPECT_EQ(profile_error("[noise]\nstep_twins = [\"cases/single_cell/apple_x08_coarse.toml\"]\ndt_factor = 0.6\n"), "");
  std::string e = profile_error("[noise]\nstep_twins = [\"cases/single_cell/grape_x08_coarse.toml\"]\ndt_factor = 0.6\n");
  EXPECT_NE(e.find("noise.step_twins: case cases/single_cell/grape_x08_coarse.toml is not in [cases] list"),
            std::string::npos)
      << e;
  e = profile_error("[noise]\nstep_twins = [\"cases/single_cell/apple_x08_coarse.toml\"]\n");
  EXPECT_NE(e.find("noise.dt_factor: missing"), std::string::npos) << e;
  e = profile_error("[noise]\nstep_twins = [\"cases/single_cell/apple_x08_coarse.toml\"]\ndt_factor = 1.5\n");
  EXPECT_NE(e.find("noise.dt_factor: must be in (0, 1]"), std::string::npos) << e;
  e = profile_error("[noise]\nstep_twin = []\n");
  EXPECT_NE(e.find("step_twin"), std::string::npos) << e;
}

}  // namespace drycell
