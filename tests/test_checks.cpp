// The validation checks report FAIL with the number when a result is broken
// on purpose: a state that never reached equilibrium, a trend reversed, a
// curve far away, a claim contradicted.
#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <fstream>
#include <map>

#include "helpers.hpp"
#include "synthetic_runs.hpp"
#include "validation/checks.hpp"
#include "validation/reference.hpp"

using namespace drycell::validation;
using drycell::test::source_path;

namespace {

StateRow row(double x, double A, bool eq = true) { return drycell::test::synthetic_row(x, A, eq); }
CaseRun tissue(const std::string& mat, const std::string& variant, double shrink) {
  return drycell::test::synthetic_tissue(mat, variant, shrink);
}
const CheckResult* find(const std::vector<CheckResult>& cs, const std::string& group, const std::string& subject) {
  return drycell::test::find_check(cs, group, subject);
}
std::vector<CaseRun> healthy() { return drycell::test::synthetic_healthy(); }

}  // namespace

TEST(Checks, HealthyResultsPassTheRequiredGroups) {
  const Reference ref = load_reference(source_path("reference_data"));
  CheckConfig cfg;
  cfg.required = {"equilibrium", "consistency"};
  const auto cs = run_checks(healthy(), ref, cfg);
  int required = 0;
  for (const auto& c : cs) {
    if (c.required) {
      ++required;
      EXPECT_EQ(c.verdict, "PASS") << c.id << " " << c.measured;
    }
  }
  EXPECT_EQ(required, 12);  // the two required groups of the six tissues: the loop judged them all
  // Claim 1 holds by construction of the synthetic data.
  const CheckResult* c1 = find(cs, "claim", "apple tissues");
  ASSERT_NE(c1, nullptr);
  EXPECT_EQ(c1->verdict, "PASS") << c1->measured;
}

TEST(Checks, StateWithoutEquilibriumFails) {
  auto runs = healthy();
  runs[0].states[2] = row(0.3, 0.65, false);
  const auto cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  const CheckResult* c = find(cs, "equilibrium", "apple_dense_quick");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->verdict, "FAIL");
  EXPECT_NE(c->measured.find("X/X0=0.3 max_time"), std::string::npos) << c->measured;
}

// A sweep the adaptive ramp stopped at the physical limit (D32) passes with
// the limit named; the same state stopped by the guard fails.
TEST(Checks, PhysicalLimitIsNamedNotFailed) {
  for (const char* reason : {"physical_limit", "unstable"}) {
    auto runs = healthy();
    runs[0].expected_states = 4;  // a fourth state, 0.1, listed after 0.3: not run after the stop
    StateRow& last = runs[0].states[2];
    last.equilibrium = false;
    last.stop_reason = reason;
    last.x_measured = 0.347;
    const auto cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
    const CheckResult* c = find(cs, "equilibrium", "apple_dense_quick");
    ASSERT_NE(c, nullptr);
    if (std::string(reason) == "physical_limit") {
      EXPECT_EQ(c->verdict, "PASS") << c->measured;
      EXPECT_NE(c->measured.find("2/4 states; X/X0=0.3: physical limit at measured X/X0 0.347"), std::string::npos)
          << c->measured;
    } else {
      EXPECT_EQ(c->verdict, "FAIL") << c->measured;
      EXPECT_NE(c->measured.find("X/X0=0.3 unstable"), std::string::npos) << c->measured;
    }
  }
}

TEST(Checks, ConsistencyOutsideThreePercentFailsWithTheNumber) {
  auto runs = healthy();
  runs[1].states[1].cell_consistency = {0.001, -0.047};
  const auto cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  const CheckResult* c = find(cs, "consistency", "apple_porous05_quick");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->verdict, "FAIL");
  EXPECT_NE(c->measured.find("-0.047"), std::string::npos) << c->measured;
}

// A dried cell whose fluid has no particle with full kernel support gives no
// consistency figure: the check does not pass over it, it says INCONCLUSIVE
// and names the state; an error outside +-3 % elsewhere still fails it.
TEST(Checks, ConsistencyNotMeasurableIsInconclusiveNotPass) {
  auto runs = healthy();
  runs[1].states[1].cell_consistency = {0.001, std::nan("")};
  runs[1].states[1].consistency_all = 0.149;
  auto cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  const CheckResult* c = find(cs, "consistency", "apple_porous05_quick");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->verdict, "INCONCLUSIVE") << c->measured;
  EXPECT_NE(c->measured.find("1 of 2 cells without a full-support particle (all-particle 0.149)"), std::string::npos)
      << c->measured;
  runs[1].states[0].cell_consistency = {0.001, 0.05};
  cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  EXPECT_EQ(find(cs, "consistency", "apple_porous05_quick")->verdict, "FAIL");
}

// A cell's error is the mean over its interior particles, and a dried cell
// at quick resolution has a handful: the check judges the mean with its
// sampling error. Within 2 standard errors of the 3 % bound it is undecided
// (INCONCLUSIVE), not PASS or FAIL; beyond them it passes or fails; a cell
// with one interior particle takes the state's pooled spread.
TEST(Checks, ConsistencyJudgedWithItsSamplingError) {
  const Reference ref = load_reference(source_path("reference_data"));
  auto verdict = [&](std::vector<double> e, std::vector<double> se, std::vector<int> n) {
    auto runs = healthy();
    for (auto& st : runs[1].states) st.cell_consistency_se = {0.001, 0.001}, st.cell_n_interior = {20, 20};
    StateRow& s = runs[1].states[1];
    s.cell_consistency = e, s.cell_consistency_se = se, s.cell_n_interior = n;
    const auto cs = run_checks(runs, ref, CheckConfig{});  // kept: find() points into it
    const CheckResult* c = find(cs, "consistency", "apple_porous05_quick");
    EXPECT_NE(c, nullptr);
    return c ? c->verdict + " | " + c->measured : std::string();
  };
  EXPECT_EQ(verdict({0.001, 0.025}, {0.001, 0.001}, {20, 20}).substr(0, 4), "PASS");
  const std::string undecided = verdict({0.001, 0.025}, {0.001, 0.004}, {20, 20});
  EXPECT_EQ(undecided.substr(0, 12), "INCONCLUSIVE") << undecided;
  EXPECT_NE(undecided.find("1 cell-state(s) within 2 standard errors of the bound"), std::string::npos) << undecided;
  // 3.4 % fails on the mean alone, but 2 standard errors reach back inside.
  EXPECT_EQ(verdict({0.001, -0.034}, {0.001, 0.004}, {20, 20}).substr(0, 12), "INCONCLUSIVE");
  const std::string beyond = verdict({0.001, -0.045}, {0.001, 0.004}, {20, 20});
  EXPECT_EQ(beyond.substr(0, 4), "FAIL") << beyond;
  EXPECT_NE(beyond.find("-0.045"), std::string::npos) << beyond;
  // One interior particle: the spread of the other cells' particles (sd 0.0045
  // here: se 0.001 over 20) is its sampling error.
  EXPECT_EQ(verdict({0.001, 0.02}, {0.001, NAN}, {20, 1}).substr(0, 4), "PASS");
  EXPECT_EQ(verdict({0.001, 0.028}, {0.001, NAN}, {20, 1}).substr(0, 12), "INCONCLUSIVE");
  EXPECT_EQ(verdict({0.001, 0.16}, {0.001, NAN}, {20, 1}).substr(0, 4), "FAIL");
  // No cell with two interior particles: nothing to judge a single one by.
  const std::string alone = verdict({0.001, 0.001}, {NAN, NAN}, {1, 1});
  EXPECT_EQ(alone.substr(0, 12), "INCONCLUSIVE") << alone;
  EXPECT_NE(alone.find("2 cell-state(s) with one interior particle"), std::string::npos) << alone;
}

// A state stopped at the physical limit (D32) is not a result: its fluid,
// however disordered, is named and not judged; the states before it are.
TEST(Checks, PhysicalLimitStateIsNotJudgedForConsistency) {
  auto runs = healthy();
  for (auto& st : runs[1].states) st.cell_nearest_ratio = {0.85, 0.82};
  StateRow& last = runs[1].states.back();
  last.equilibrium = false;
  last.stop_reason = "physical_limit";
  last.cell_consistency = {0.31, std::nan("")};
  last.cell_nearest_ratio = {0.002, 0.002};
  const auto cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  const CheckResult* c = find(cs, "consistency", "apple_porous05_quick");
  EXPECT_EQ(c->verdict, "PASS") << c->measured;
  EXPECT_NE(c->measured.find("X/X0=0.3 stopped at the physical limit, not judged"), std::string::npos) << c->measured;
  EXPECT_EQ(find(cs, "fluid_order", "apple_porous05_quick")->verdict, "PASS");
  runs[1].states[1].cell_consistency = {0.001, 0.05};  // an equilibrium state outside 3 % still fails
  EXPECT_EQ(find(run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{}), "consistency",
                 "apple_porous05_quick")->verdict,
            "FAIL");
}

// A mass balance that is not a number fails the check (std::max would have
// passed over it and left the other states' error).
TEST(Checks, MassBalanceNotANumberFails) {
  auto runs = healthy();
  auto cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  EXPECT_EQ(find(cs, "mass_balance", "apple_porous05_quick")->verdict, "PASS");
  runs[1].states[0].mass_balance = std::nan("");
  cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  const CheckResult* c = find(cs, "mass_balance", "apple_porous05_quick");
  EXPECT_EQ(c->verdict, "FAIL") << c->measured;
  EXPECT_NE(c->measured.find("nan"), std::string::npos) << c->measured;
}

// A state the guard stopped has no result, so no balance: the check judges the
// states that ran and names the one it left to containment; a NaN balance in a
// state that did end still fails.
TEST(Checks, MassBalanceLeavesAStoppedStateToContainment) {
  auto runs = healthy();
  StateRow& last = runs[1].states.back();
  last.mass_balance = std::nan(""), last.stop_reason = "unstable", last.equilibrium = false;
  auto cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  const CheckResult* c = find(cs, "mass_balance", "apple_porous05_quick");
  EXPECT_EQ(c->verdict, "PASS") << c->measured;
  EXPECT_NE(c->measured.find("unstable: no result"), std::string::npos) << c->measured;
  EXPECT_EQ(find(cs, "containment", "apple_porous05_quick")->verdict, "FAIL");
  last.stop_reason = "max_time";  // ended, but its balance is not a number
  cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  EXPECT_EQ(find(cs, "mass_balance", "apple_porous05_quick")->verdict, "FAIL");
  for (auto& s : runs[1].states) s.stop_reason = "unstable";  // nothing ran to an end
  cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  EXPECT_EQ(find(cs, "mass_balance", "apple_porous05_quick")->verdict, "NOT APPLICABLE");
}

// An end point extrapolated below the moisture where the model stopped at
// its physical limit says so beside the number.
TEST(Checks, EndpointBeyondThePhysicalLimitIsNamed) {
  auto runs = healthy();
  for (auto& c : runs) {
    StateRow lim = c.states.back();
    lim.x_nominal = 0.2, lim.x_measured = 0.25, lim.equilibrium = false, lim.stop_reason = "physical_limit";
    c.states.push_back(lim);
  }
  const auto cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  int named = 0;
  for (const auto& c : cs)
    if (c.group == "endpoint" && c.measured.find("extrapolated") != std::string::npos) {
      EXPECT_NE(c.measured.find("[beyond the model's physical limit at measured X/X0 0.25]"), std::string::npos)
          << c.measured;
      ++named;
    }
  EXPECT_GT(named, 0);
}

TEST(Checks, ReversedTrendFails) {
  auto runs = healthy();
  for (auto& c : runs)
    if (c.material == "apple")
      for (auto& s : c.states) s.A = 1 + 0.3 * (1 - s.x_nominal);  // area grows as the tissue dries
  const auto cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  bool seen = false;
  for (const auto& c : cs)
    if (c.group == "trend" && c.check.rfind("A/A0 direction against mayor2005", 0) == 0 && c.subject == "apple tissue") {
      seen = true;
      EXPECT_EQ(c.verdict, "FAIL");
      EXPECT_NE(c.measured.find("increasing"), std::string::npos) << c.measured;
    }
  EXPECT_TRUE(seen);
}

TEST(Checks, DigitisedCurveIsUsedAndJudged) {
  namespace fs = std::filesystem;
  const fs::path dir = drycell::test::temp_path("drycell_ref_test");
  fs::remove_all(dir);
  fs::create_directories(dir / "curves");
  for (const char* f : {"literature_points.csv", "literature_trends.csv", "paper_claims.csv"})
    fs::copy_file(source_path(std::string("reference_data/") + f), dir / f);
  std::ofstream(dir / "curves" / "apple_A.csv") << "# source: test\n# figure: none\n# material: apple\n"
                                                   "# quantity: A/A0\nx_over_x0,value,band\n1.0,1.0,\n0.3,0.9,0.02\n";
  const Reference ref = load_reference(dir.string());
  ASSERT_EQ(ref.curves.size(), 1u);
  EXPECT_NEAR(ref.curves[0].at(0.65), 0.95, 1e-12);
  const auto cs = run_checks(healthy(), ref, CheckConfig{});
  const CheckResult* c = find(cs, "curve", "apple_dense_quick");
  ASSERT_NE(c, nullptr);
  // Model A/A0 = 1 - 0.5 (1 - x): 0.8 and 0.65 at 0.6 and 0.3 against 0.943 and 0.9.
  EXPECT_EQ(c->verdict, "FAIL");
  EXPECT_NE(c->measured.find("RMS"), std::string::npos);
  auto verdict_against = [&](const std::string& points, const std::vector<CaseRun>& runs) {
    std::ofstream(dir / "curves" / "apple_A.csv") << "# source: test\n# figure: none\n# material: apple\n"
                                                     "# quantity: A/A0\nx_over_x0,value,band\n"
                                                  << points;
    const auto res = run_checks(runs, load_reference(dir.string()), CheckConfig{});
    const CheckResult* r = find(res, "curve", "apple_dense_quick");
    return r ? r->verdict.text() + std::string(" | ") + r->measured : std::string("missing");
  };
  // The model's own curve: PASS.
  const std::string own = "1.0,1.0,\n0.6,0.8,\n0.3,0.65,0.02\n";
  EXPECT_EQ(verdict_against(own, healthy()).substr(0, 4), "PASS");
  // Read at the moisture the cells hold: the same areas at measured X/X0 0.8
  // and 0.5 (cells that kept water) are 0.1 and 0.1 off that curve.
  auto wet = healthy();
  wet[0].states[1].x_measured = 0.8, wet[0].states[2].x_measured = 0.5;
  EXPECT_EQ(verdict_against(own, wet).substr(0, 4), "FAIL");
  // A curve that covers none of the states decides nothing.
  const std::string none = verdict_against("0.45,0.8,\n0.4,0.75,\n", healthy());
  EXPECT_EQ(none.substr(0, 14), "NOT APPLICABLE") << none;
  EXPECT_NE(none.find("over 0 states"), std::string::npos) << none;
  // A field that is not a finite number is refused, naming the file and line
  // (strtod would read "nan", and an unchecked band "0.o5" as no band).
  for (const char* bad : {"1.0,1.0,\n0.3,0.9,0.o5\n", "1.0,nan,\n0.3,0.9,\n", "1.0,1.0,\ninf,0.9,\n",
                          "1.0,1.0,\n0.3,0.9,-0.1\n", "1.5,1.0,\n0.3,0.9,\n"}) {
    std::ofstream(dir / "curves" / "apple_A.csv") << "# source: test\n# figure: none\n# material: apple\n"
                                                     "# quantity: A/A0\nx_over_x0,value,band\n"
                                                  << bad;
    try {
      load_reference(dir.string());
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("apple_A.csv: line "), std::string::npos) << e.what();
    }
  }
  fs::remove_all(dir);
}

TEST(Checks, DirectionWords) {
  EXPECT_EQ(direction(-0.3, 0.02), "decreasing");
  EXPECT_EQ(direction(0.01, 0.02), "constant");
  EXPECT_TRUE(direction_matches("slightly decreasing", "constant"));
  EXPECT_TRUE(direction_matches("constant (shape unchanged)", "constant"));
  EXPECT_FALSE(direction_matches("increasing", "decreasing"));
}

// The moisture check of the paper's protocol: a dried state must hold the
// water of its X/X0 to +-0.005; under the turgor-controlled reading the same
// comparison is reported in its own, non-required group.
TEST(Checks, MoistureHeldPassesMoistureKeptFails) {
  const Reference ref = load_reference(source_path("reference_data"));
  auto runs = healthy();
  for (auto& c : runs) c.reading = "prescribed_moisture";
  CheckConfig pm;
  pm.judged_reading = "prescribed_moisture";
  auto cs = run_checks(runs, ref, pm);
  const CheckResult* ok = find(cs, "moisture", "apple_dense_quick");
  ASSERT_NE(ok, nullptr);
  EXPECT_EQ(ok->verdict, "PASS") << ok->measured;
  runs[0].states[2].x_measured = 0.31;  // 0.01 more water than X/X0 = 0.3 names
  cs = run_checks(runs, ref, pm);
  const CheckResult* bad = find(cs, "moisture", "apple_dense_quick");
  ASSERT_NE(bad, nullptr);
  EXPECT_EQ(bad->verdict, "FAIL");
  EXPECT_NE(bad->measured.find("0.31"), std::string::npos) << bad->measured;
  runs[0].reading = "turgor_controlled";
  cs = run_checks(runs, ref, CheckConfig{});
  const CheckResult* turgor = find(cs, "moisture_turgor", "apple_dense_quick");
  ASSERT_NE(turgor, nullptr);
  EXPECT_EQ(turgor->verdict, "FAIL");
}

// A claim decided by less than the cells' own scatter is INCONCLUSIVE; the
// same difference with a tight scatter is PASS, and reversed beyond it FAIL.
TEST(Checks, ClaimWithinTheNoiseIsInconclusive) {
  const Reference ref = load_reference(source_path("reference_data"));
  auto scatter = [](std::vector<CaseRun>& runs, double sd) {
    for (auto& c : runs)
      for (auto& s : c.states) {
        s.cell_norm["A/A0"].clear();
        for (int k = 0; k < 39; ++k) s.cell_norm["A/A0"].push_back(s.A + sd * ((k % 2) ? 1 : -1));
      }
  };
  auto runs = healthy();  // apple dense 0.65, porous05 0.685 at X/X0 = 0.3: 0.035 apart
  // find() points into the results: the row is copied before they go.
  auto claim1 = [&] {
    const auto cs = run_checks(runs, ref, CheckConfig{});
    const CheckResult* c = find(cs, "claim", "apple tissues");
    return c ? *c : CheckResult{};
  };
  scatter(runs, 0.2);  // standard error 0.032 a tissue: margin 0.091
  CheckResult c1 = claim1();
  EXPECT_EQ(c1.verdict, "INCONCLUSIVE") << c1.measured;
  scatter(runs, 0.01);  // margin 0.0045
  c1 = claim1();
  EXPECT_EQ(c1.verdict, "PASS") << c1.measured;
  for (auto& c : runs)
    if (c.material == "apple" && c.variant != "dense") c.states[2].A = 0.55;  // porous shrink more
  scatter(runs, 0.01);
  c1 = claim1();
  EXPECT_EQ(c1.verdict, "FAIL") << c1.measured;
}

// The margin is the larger of the scatter and the resolution term: a
// difference that moves more than itself with resolution decides nothing.
TEST(Checks, ResolutionChangeSetsTheMargin) {
  EXPECT_EQ(judge(0.05, noise_margin(0, 0, 0.2 * 0.7)), "INCONCLUSIVE");
  EXPECT_EQ(judge(0.05, noise_margin(0, 0, 0.01)), "PASS");
  EXPECT_EQ(judge(-0.05, noise_margin(0.001, 0.001, 0.01)), "FAIL");
  EXPECT_EQ(combine({"PASS", "INCONCLUSIVE"}), "INCONCLUSIVE");
  EXPECT_EQ(combine({"PASS", "INCONCLUSIVE", "FAIL"}), "FAIL");
  EXPECT_EQ(combine({}), "NOT APPLICABLE");
}

// The literature end point (X/X0 = 0.01) is compared on the measured-X/X0
// curve: inside the sweep by interpolation, beyond it by the stated linear
// extrapolation, flagged; it can pass and fail.
TEST(Checks, EndpointInterpolatesOrExtrapolatesOnMeasuredMoisture) {
  CaseRun c = tissue("apple", "dense", 0.5);  // A/A0 1, 0.8, 0.65 at 1, 0.6, 0.3
  const auto A = [](const StateRow& r) { return r.A; };
  EndpointValue in = value_at_moisture(c, A, 0.45);
  EXPECT_FALSE(in.extrapolated);
  EXPECT_NEAR(in.value, 0.725, 1e-12);
  EndpointValue out = value_at_moisture(c, A, 0.01);
  EXPECT_TRUE(out.extrapolated);
  EXPECT_NEAR(out.value, 0.65 + 0.5 * (0.01 - 0.3), 1e-12);
  c.states[2].x_measured = 0.45;  // the state held more water than named: the curve is read where it is
  EXPECT_NEAR(value_at_moisture(c, A, 0.45).value, 0.65, 1e-12);
  // Ending at 0.45 the sweep spans 0.55, more than the 0.44 to go: extrapolated.
  // Ending at 0.85 it spans 0.15 against 0.84 to go: too far.
  EXPECT_TRUE(value_at_moisture(c, A, 0.01).extrapolated);
  c.states[1].x_measured = 0.9, c.states[2].x_measured = 0.85;
  const EndpointValue far = value_at_moisture(c, A, 0.01);
  EXPECT_TRUE(far.too_far);
  EXPECT_FALSE(std::isfinite(far.value));
  const Reference ref = load_reference(source_path("reference_data"));
  auto runs = healthy();
  auto cs = run_checks(runs, ref, CheckConfig{});
  std::map<std::string, std::string> verdict;  // quantity -> verdict over the three apple tissues
  for (const auto& r : cs)
    if (r.group == "endpoint" && r.subject == "apple tissue") {
      EXPECT_NE(r.reason.find("EXTRAPOLATED"), std::string::npos);
      verdict[r.check.substr(0, r.check.find(' '))] = r.verdict.text();
    }
  // Extrapolated to 0.01 through 0.6 and 0.3: A/A0 0.505-0.604 against 0.40,
  // FAIL; R/R0 0.901 against 1.05, FAIL; C/C0 0.9505 against 1.00 within
  // 0.05, PASS.
  EXPECT_EQ(verdict["A/A0"], "FAIL");
  EXPECT_EQ(verdict["R/R0"], "FAIL");
  EXPECT_EQ(verdict["C/C0"], "PASS");
}

// A fluid whose cells keep their particles apart passes the order check; one
// whose particles pair up fails it, whatever its consistency error says.
TEST(Checks, ClumpedFluidFailsTheOrderCheck) {
  const Reference ref = load_reference(source_path("reference_data"));
  auto runs = healthy();
  for (auto& c : runs)
    for (auto& s : c.states) s.cell_nearest_ratio = {0.85, 0.82};
  auto cs = run_checks(runs, ref, CheckConfig{});
  const CheckResult* ok = find(cs, "fluid_order", "apple_dense_quick");
  ASSERT_NE(ok, nullptr);
  EXPECT_EQ(ok->verdict, "PASS") << ok->measured;
  runs[0].states[2].cell_nearest_ratio = {0.85, 0.24};  // the 0.3 state of a prescribed-moisture cell
  cs = run_checks(runs, ref, CheckConfig{});
  const CheckResult* bad = find(cs, "fluid_order", "apple_dense_quick");
  EXPECT_EQ(bad->verdict, "FAIL");
  EXPECT_NE(bad->measured.find("0.24"), std::string::npos) << bad->measured;
  // A ratio that is not a number (a cell with no fluid pair) fails, whatever the other cells say.
  runs[0].states[2].cell_nearest_ratio = {0.85, std::nan("")};
  cs = run_checks(runs, ref, CheckConfig{});
  const CheckResult* nan = find(cs, "fluid_order", "apple_dense_quick");
  EXPECT_EQ(nan->verdict, "FAIL") << nan->measured;
  EXPECT_NE(nan->measured.find("not a number at X/X0=0.3 cell 1"), std::string::npos) << nan->measured;
  runs[0].states.clear();
  cs = run_checks(runs, ref, CheckConfig{});
  EXPECT_EQ(find(cs, "fluid_order", "apple_dense_quick")->verdict, "NOT APPLICABLE");
  // With no state there is nothing to judge: the other per-case checks say so too.
  EXPECT_EQ(find(cs, "consistency", "apple_dense_quick")->verdict, "NOT APPLICABLE");
  EXPECT_EQ(find(cs, "mass_balance", "apple_dense_quick")->verdict, "NOT APPLICABLE");
}

// A case of the other reading, run beside the judged ones for the report's
// comparison, gets its health checks in groups of its own, never required,
// and changes no literature or claim verdict.
TEST(Checks, OtherReadingIsShownNotJudged) {
  const Reference ref = load_reference(source_path("reference_data"));
  CheckConfig cfg;
  cfg.required = {"consistency"};
  const auto base = run_checks(healthy(), ref, cfg);
  auto runs = healthy();
  CaseRun pm = tissue("apple", "dense_prescribed", 0.9);
  pm.reading = "prescribed_moisture";
  pm.states[2].cell_consistency = {0.12, 0.02};  // past the paper's 3 %
  runs.push_back(pm);
  const auto cs = run_checks(runs, ref, cfg);
  const CheckResult* c = find(cs, "consistency_other_reading", "apple_dense_prescribed_quick");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->verdict, "FAIL");
  EXPECT_FALSE(c->required);
  EXPECT_EQ(find(cs, "consistency", "apple_dense_prescribed_quick"), nullptr);
  // Judged on the prescribed reading instead, the same case is required and fails the profile.
  cfg.judged_reading = "prescribed_moisture";
  const auto judged_pm = run_checks(runs, ref, cfg);  // kept: find() points into it
  const CheckResult* r = find(judged_pm, "consistency", "apple_dense_prescribed_quick");
  ASSERT_NE(r, nullptr);
  EXPECT_TRUE(r->required);
  EXPECT_EQ(r->verdict, "FAIL");
  // Every literature and claim verdict is what it was without the extra case.
  auto judged = [](const std::vector<CheckResult>& v) {
    std::map<std::string, std::string> m;
    for (const auto& x : v)
      if (x.group == "trend" || x.group == "endpoint" || x.group == "curve" || x.group == "claim" ||
          x.group == "fresh_shape")
        m[x.group + "|" + x.check + "|" + x.subject] = x.verdict + " " + x.measured;
    return m;
  };
  EXPECT_FALSE(judged(base).empty());
  EXPECT_EQ(judged(base), judged(cs));
}

// Containment fails with the guard's own line when a state stopped unstable;
// the fresh shape passes within its 10 % band of the literature's fresh mean
// (apple 20,000 um2), fails outside it, and says NOT APPLICABLE with no fresh state.
TEST(Checks, ContainmentAndFreshShapeGiveTheirVerdicts) {
  const Reference ref = load_reference(source_path("reference_data"));
  auto verdict = [&](const std::vector<CaseRun>& runs, const std::string& group, const std::string& subject,
                     const std::string& check) {
    for (const auto& c : run_checks(runs, ref, CheckConfig{}))
      if (c.group == group && c.subject == subject && c.check.rfind(check, 0) == 0)
        return c.verdict.text() + std::string(" | ") + c.measured;
    return std::string("missing");
  };
  auto runs = healthy();
  EXPECT_EQ(verdict(runs, "containment", "apple_dense_quick", "").substr(0, 4), "PASS");
  runs[0].states[2].stop_reason = "unstable";
  runs[0].states[2].diagnostic = "fluid_escaped at step 1234";
  const std::string broken = verdict(runs, "containment", "apple_dense_quick", "");
  EXPECT_EQ(broken.substr(0, 4), "FAIL") << broken;
  EXPECT_NE(broken.find("X/X0=0.3: fluid_escaped at step 1234"), std::string::npos) << broken;

  runs = healthy();
  for (auto& c : runs) c.states[0].mean_A_um2 = 20500;
  EXPECT_EQ(verdict(runs, "fresh_shape", "apple tissue", "A_um2").substr(0, 4), "PASS");
  runs[1].states[0].mean_A_um2 = 30000;  // one tissue's fresh cells half as large again
  const std::string big = verdict(runs, "fresh_shape", "apple tissue", "A_um2");
  EXPECT_EQ(big.substr(0, 4), "FAIL") << big;
  EXPECT_NE(big.find("porous05 3e+04"), std::string::npos) << big;  // three digits
  for (auto& c : runs) c.states.clear();
  EXPECT_EQ(verdict(runs, "fresh_shape", "apple tissue", "A_um2").substr(0, 14), "NOT APPLICABLE");
}
