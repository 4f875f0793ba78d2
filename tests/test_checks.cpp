// The validation checks report FAIL with the number when a result is broken
// on purpose: a state that never reached equilibrium, a trend reversed, a
// curve far away, a claim contradicted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "helpers.hpp"
#include "validation/checks.hpp"
#include "validation/reference.hpp"

using namespace drycell::validation;
using drycell::test::source_path;

namespace {

StateRow row(double x, double A, bool eq = true) {
  StateRow r;
  r.x_nominal = x;
  r.x_measured = x;
  r.A = A, r.D = std::sqrt(A), r.P = std::sqrt(A), r.R = 1 - 0.1 * (1 - x), r.EL = 1 + 0.1 * (1 - x), r.C = 1 - 0.05 * (1 - x);
  r.iA = r.A, r.iD = r.D, r.iP = r.P, r.iR = r.R, r.iEL = r.EL, r.iC = r.C;
  r.porosity_norm = 1 - 0.2 * (1 - x);
  r.pore_A_norm = A;
  r.equilibrium = eq;
  r.stop_reason = eq ? "equilibrium" : "max_time";
  r.cell_consistency = {0.001, -0.002};
  return r;
}

CaseRun tissue(const std::string& mat, const std::string& variant, double shrink) {
  CaseRun c;
  c.name = mat + "_" + variant + "_quick";
  c.material = mat, c.scene = "tissue", c.variant = variant, c.resolution = "quick";
  c.expected_states = 3;
  for (double x : {1.0, 0.6, 0.3}) c.states.push_back(row(x, 1 - shrink * (1 - x)));
  return c;
}

const CheckResult* find(const std::vector<CheckResult>& cs, const std::string& group, const std::string& subject) {
  for (const auto& c : cs)
    if (c.group == group && c.subject.find(subject) != std::string::npos) return &c;
  return nullptr;
}

std::vector<CaseRun> healthy() {
  return {tissue("apple", "dense", 0.5), tissue("apple", "porous05", 0.45), tissue("apple", "porous20", 0.40),
          tissue("grape", "dense", 0.7), tissue("grape", "porous05", 0.65), tissue("grape", "porous20", 0.6)};
}

}  // namespace

TEST(Checks, HealthyResultsPassTheRequiredGroups) {
  const Reference ref = load_reference(source_path("reference_data"));
  CheckConfig cfg;
  cfg.required = {"equilibrium", "consistency"};
  const auto cs = run_checks(healthy(), ref, cfg);
  for (const auto& c : cs) {
    if (c.required) {
      EXPECT_EQ(c.verdict, "PASS") << c.id << " " << c.measured;
    }
  }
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

TEST(Checks, ConsistencyOutsideThreePercentFailsWithTheNumber) {
  auto runs = healthy();
  runs[1].states[1].cell_consistency = {0.001, -0.047};
  const auto cs = run_checks(runs, load_reference(source_path("reference_data")), CheckConfig{});
  const CheckResult* c = find(cs, "consistency", "apple_porous05_quick");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->verdict, "FAIL");
  EXPECT_NE(c->measured.find("-0.047"), std::string::npos) << c->measured;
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
  const fs::path dir = fs::temp_directory_path() / "drycell_ref_test";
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
  fs::remove_all(dir);
}

TEST(Checks, DirectionWords) {
  EXPECT_EQ(direction(-0.3, 0.02), "decreasing");
  EXPECT_EQ(direction(0.01, 0.02), "constant");
  EXPECT_TRUE(direction_matches("slightly decreasing", "constant"));
  EXPECT_TRUE(direction_matches("constant (shape unchanged)", "constant"));
  EXPECT_FALSE(direction_matches("increasing", "decreasing"));
}
