// The whole check list on a fixed synthetic set of runs, written as
// checks.csv and compared with the text recorded before the checks were split
// into units (tests/fixtures/checks_csv/expected.csv): every id, group,
// wording, number and verdict stays as it was. Regenerate only for a change
// meant to change the checks: DRYCELL_REGENERATE_CHECKS_CSV=1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "helpers.hpp"
#include "validation/checks.hpp"
#include "validation/checks/case_set.hpp"
#include "validation/reference.hpp"
#include "validation/report_data.hpp"

using namespace drycell::validation;
using drycell::test::source_path;

namespace {

// A state whose metrics follow x with the case's own rates, plus per-cell
// scatter (k-dependent, so standard errors are not zero) and, for a porous
// tissue, per-pore areas.
StateRow state(double x, double shrink, int cells, int pores, double spread) {
  StateRow r;
  r.x_nominal = x;
  r.x_measured = x + 0.0017 * (1 - x);
  r.A = 1 - shrink * (1 - x), r.D = std::sqrt(r.A), r.P = 1 - (0.17 + 0.06 * shrink) * (1 - x);
  r.R = 1 - 0.08 * (1 - x), r.EL = 1 + 0.13 * (1 - x), r.C = 1 - 0.04 * (1 - x);
  r.iA = r.A * 0.99, r.iD = r.D, r.iP = r.P, r.iR = r.R, r.iEL = r.EL, r.iC = r.C;
  r.porosity = pores ? 0.01 * pores : 0;
  r.porosity_norm = 1 - 0.37 * (1 - x) / (1 + pores);
  r.pore_A_norm = 1 - 0.3 * (1 - x) / (1 + 0.5 * pores);
  r.mass_balance = 3e-13 * (1 - x);
  r.equilibrium = true;
  r.stop_reason = "equilibrium";
  r.mean_A_um2 = 31000 * r.A, r.mean_P_um = 650 * r.P, r.mean_D_um = 200 * r.D;
  r.mean_R = 0.86 * r.R, r.mean_EL = 1.12 * r.EL, r.mean_C = 0.9 * r.C;
  for (int k = 0; k < cells; ++k) {
    const double d = spread * ((k % 3) - 1) * (1.5 - x);
    r.cell_consistency.push_back(0.004 * ((k % 5) - 2) * (2 - x));
    r.cell_nearest_ratio.push_back(0.83 - 0.01 * (k % 4) - 0.05 * (1 - x));
    r.cell_norm["A/A0"].push_back(r.A + d), r.cell_norm["P/P0"].push_back(r.P + 0.5 * d);
    r.cell_norm["D/D0"].push_back(r.D + d), r.cell_norm["R/R0"].push_back(r.R - d);
    r.cell_norm["EL/EL0"].push_back(r.EL + d), r.cell_norm["C/C0"].push_back(r.C - 0.5 * d);
  }
  for (int k = 0; k < pores; ++k) r.pore_A_norm_each.push_back(r.pore_A_norm + spread * ((k % 2) ? 1 : -1));
  return r;
}

CaseRun run(const std::string& mat, const std::string& scene, const std::string& variant, const std::string& res,
            std::vector<double> xs, double shrink, int pores, double spread) {
  CaseRun c;
  c.name = mat + "_" + variant + "_" + res;
  c.material = mat, c.scene = scene, c.variant = variant, c.resolution = res;
  c.expected_states = static_cast<int>(xs.size());
  const int cells = scene == "tissue" ? 12 : 1;
  for (double x : xs) c.states.push_back(state(x, shrink, cells, pores, spread));
  return c;
}

std::vector<CaseRun> fixed_runs() {
  const std::vector<double> sweep = {1.0, 0.8, 0.6, 0.4, 0.3};
  std::vector<CaseRun> r = {
      run("apple", "tissue", "dense", "quick", sweep, 0.5, 0, 0.004),
      run("apple", "tissue", "porous05", "quick", sweep, 0.46, 3, 0.006),
      run("apple", "tissue", "porous20", "quick", sweep, 0.41, 8, 0.02),
      run("apple", "tissue", "dense", "paper", sweep, 0.51, 0, 0.003),
      run("grape", "tissue", "dense", "quick", sweep, 0.7, 0, 0.005),
      run("grape", "tissue", "porous05", "quick", sweep, 0.69, 3, 0.03),
      run("grape", "tissue", "porous20", "quick", sweep, 0.72, 8, 0.003),
      run("apple", "single_cell", "fresh", "quick", {1.0}, 0.5, 0, 0),
      run("apple", "single_cell", "x03", "quick", {1.0, 0.3}, 0.55, 0, 0),
      run("grape", "single_cell", "x03", "quick", {1.0, 0.3}, 0.75, 0, 0),
      run("apple", "tissue", "dense_prescribed", "quick", sweep, 0.62, 0, 0.004),
      run("grape", "single_cell", "prescribed", "quick", {1.0, 0.8, 0.6}, 0.6, 0, 0),
  };
  // Broken on purpose: a state short of equilibrium, an unstable one, a
  // state not run, a consistency error past 3 %, moisture not held.
  r[5].states[4].equilibrium = false, r[5].states[4].stop_reason = "max_time";
  r[6].states[4].equilibrium = false, r[6].states[4].stop_reason = "unstable";
  r[6].states[4].diagnostic = "fluid particle 17 outside its wall (cell 3)";
  r[9].expected_states = 3;
  r[2].states[2].cell_consistency[4] = -0.041;
  r[10].reading = "prescribed_moisture", r[11].reading = "prescribed_moisture";
  r[10].states[3].x_measured = 0.4093;
  r[11].states[2].cell_nearest_ratio[0] = 0.41;
  r[4].states[1].mass_balance = 2e-9;
  return r;
}

Reference with_curves(Reference ref) {
  RefCurve a;
  a.file = "apple_A.csv", a.source = "synthetic", a.figure = "Fig. 0", a.material = "apple", a.quantity = "A/A0";
  a.x = {1.0, 0.6, 0.3}, a.value = {1.0, 0.83, 0.7}, a.band = {NAN, 0.02, 0.03};
  RefCurve g = a;
  g.file = "grape_P.csv", g.material = "grape", g.quantity = "P/P0", g.band = {NAN, NAN, NAN};
  ref.curves = {a, g};
  return ref;
}

// The metadata the runner takes from the case files (pores, layout, wall
// particles a side, states), as the library's cases of these names have it.
std::vector<CaseRun> with_metadata(std::vector<CaseRun> rs) {
  for (auto& c : rs) {
    c.removed_cells = c.variant == "porous05" ? 2 : (c.variant == "porous20" ? 8 : 0);
    c.layout_cells = c.scene == "tissue" ? 40 : 1;
    c.per_side = c.scene == "tissue" ? (c.resolution == "paper" ? 16 : 6) : 8;
    for (const auto& s : c.states) c.planned_states.push_back(s.x_nominal);
  }
  return rs;
}

std::string produced(const std::vector<CaseRun>& runs) {
  const Reference ref = load_reference(source_path("reference_data"));
  CheckConfig turgor;
  turgor.required = {"consistency", "equilibrium", "containment", "mass_balance", "moisture"};
  CheckConfig prescribed = turgor;
  prescribed.judged_reading = "prescribed_moisture";
  return checks_csv(run_checks(runs, ref, turgor)) + checks_csv(run_checks(runs, with_curves(ref), prescribed));
}

}  // namespace

TEST(ChecksCsv, FixedRunsGiveTheRecordedText) {
  const std::string path = source_path("tests/fixtures/checks_csv/expected.csv");
  const std::string got = produced(fixed_runs());
  if (std::getenv("DRYCELL_REGENERATE_CHECKS_CSV")) {
    std::ofstream(path, std::ios::binary) << got;
    GTEST_SKIP() << "wrote " << path;
  }
  std::ifstream f(path, std::ios::binary);
  ASSERT_TRUE(f) << path;
  std::ostringstream want;
  want << f.rdbuf();
  EXPECT_EQ(got, want.str());
}

// The same runs carrying the case files' metadata select the same cases:
// the units read metadata, the names only where a hand-built run has none.
TEST(ChecksCsv, CaseMetadataGivesTheSameText) {
  std::ifstream f(source_path("tests/fixtures/checks_csv/expected.csv"), std::ios::binary);
  std::ostringstream want;
  want << f.rdbuf();
  ASSERT_FALSE(want.str().empty());
  EXPECT_EQ(produced(with_metadata(fixed_runs())), want.str());
}

// Metadata wins over the name: a tissue with removed cells is porous
// whatever it is called, one without is dense, and a smaller layout is no
// part of the porosity series.
TEST(ChecksCsv, CasesAreChosenByMetadata) {
  auto runs = with_metadata(fixed_runs());
  runs[1].variant = "holey";    // apple porous05: 2 cells removed
  runs[2].removed_cells = 0;    // apple "porous20" without pores
  CaseRun mini = runs[1];
  mini.name = "apple_mini_quick", mini.layout_cells = 13;
  runs.push_back(mini);
  const auto porous = select(runs, {"apple", "tissue", Porosity::Porous, true});
  ASSERT_EQ(porous.size(), 1u);
  EXPECT_EQ(porous[0]->variant, "holey");
  EXPECT_EQ(select(runs, {"apple", "tissue", Porosity::Porous}).size(), 2u);  // the mini tissue outside the series
  EXPECT_EQ(select(runs, {"apple", "tissue", Porosity::Dense, true}).size(), 4u);
}

// The report's first page and verdict matrix (issue 17 point 8): tidy tables
// of the check list, the group's verdict its worst one.
TEST(ReportData, GroupVerdictsMatrixAndFindings) {
  auto check = [](std::string id, std::string group, std::string case_name, Verdict v, bool required) {
    CheckResult c{id, group, "a check", case_name.empty() ? "apple tissues" : case_name, v, "0.5", "0.4", "+-0.1", "",
                  required, case_name};
    return c;
  };
  const std::vector<CheckResult> cs = {
      check("mass_balance-1", "mass_balance", "apple_x06", Verdict::Pass, true),
      check("mass_balance-2", "mass_balance", "grape_x06", Verdict::Fail, true),
      check("trend-3", "trend", "", Verdict::Pass, false),
      check("trend-4", "trend", "", Verdict::NotApplicable, false),
      check("claim-5", "claim", "", Verdict::Inconclusive, false),
      check("claim-6", "claim", "", Verdict::Pass, false),
  };
  EXPECT_EQ(group_verdicts_csv(cs),
            "group,required,checks,pass,fail,inconclusive,not_applicable,verdict\n"
            "mass_balance,1,2,1,1,0,0,FAIL\n"
            "trend,0,2,1,0,0,1,PASS\n"
            "claim,0,2,1,0,1,0,INCONCLUSIVE\n");
  EXPECT_EQ(verdict_matrix_csv(cs),
            "case,group,verdict\n"
            "apple_x06,mass_balance,PASS\n"
            "grape_x06,mass_balance,FAIL\n"
            "(literature_and_claims),trend,PASS\n"
            "(literature_and_claims),claim,INCONCLUSIVE\n");
  const std::string f = findings_txt({}, cs, Reference{});
  EXPECT_EQ(f.rfind("Verdict: FAIL. 6 checks: 3 PASS, 1 FAIL, 1 INCONCLUSIVE, 1 NOT APPLICABLE; 1 of the 2 required", 0), 0u)
      << f;
  EXPECT_NE(f.find("trend (not required): 1 of 1 judged checks pass (1 not applicable)."), std::string::npos) << f;
  EXPECT_NE(f.find("Undecided (within the runs' noise): a check (apple tissues; expected 0.4): 0.5."), std::string::npos)
      << f;
  EXPECT_NE(f.find("\nDrying readings: "), std::string::npos) << f;
}
