// Each of the paper's claims (validation/checks/claims.cpp) gives each of its
// verdicts: PASS on synthetic tissues that behave as the paper says, FAIL
// when one number is turned against it beyond the margin, INCONCLUSIVE when
// the difference is inside the cells' (pores') own scatter, NOT APPLICABLE
// when the cases it compares are missing. (Claim 1: test_checks.cpp.)
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "helpers.hpp"
#include "synthetic_runs.hpp"
#include "validation/reference.hpp"

using namespace drycell::validation;
using namespace drycell::test;

namespace {

// A claim's row, told apart by the claim's words (reference_data/paper_claims.csv)
// and its subject; "missing" if the checks wrote none.
std::string claim_verdict(const std::vector<CaseRun>& runs, const std::string& subject, const std::string& claim) {
  static const Reference ref = load_reference(source_path("reference_data"));
  for (const auto& c : run_checks(runs, ref, CheckConfig{}))
    if (c.group == "claim" && c.subject.find(subject) != std::string::npos && c.check.find(claim) != std::string::npos)
      return c.verdict.text();
  return "missing";
}

// Per-sample values around a mean with the given standard deviation.
std::vector<double> spread(double mean, double sd, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(mean + sd * ((k % 2) ? 1 : -1));
  return v;
}

// The 0.3 state of the named case.
StateRow& at03(std::vector<CaseRun>& runs, const std::string& name) {
  for (auto& c : runs)
    if (c.name == name) return c.states.at(2);
  throw std::runtime_error("no case " + name);
}

}  // namespace

// Claim 2: every pore shrinks (pore A/A0 < 1 at the lowest common state).
TEST(Claims, PoresShrinkGivesEachVerdict) {
  const std::string s = "apple porous tissues", src = "Pores shrink during drying";
  auto runs = synthetic_healthy();  // pore A/A0 0.685 and 0.72 at 0.3
  EXPECT_EQ(claim_verdict(runs, s, src), "PASS");
  for (const char* c : {"apple_porous05_quick", "apple_porous20_quick"}) {
    at03(runs, c).pore_A_norm = 0.97;
    at03(runs, c).pore_A_norm_each = spread(0.97, 0.1, 10);  // standard error 0.033: margin 0.067 > 0.03
  }
  EXPECT_EQ(claim_verdict(runs, s, src), "INCONCLUSIVE");
  at03(runs, "apple_porous20_quick").pore_A_norm = 1.2;  // a pore that grew beyond its scatter
  EXPECT_EQ(claim_verdict(runs, s, src), "FAIL");
  runs = synthetic_healthy();
  std::erase_if(runs, [](const CaseRun& c) { return c.material == "apple" && c.variant != "dense"; });
  EXPECT_EQ(claim_verdict(runs, s, src), "NOT APPLICABLE");
}

// Claim 3: the pores of the most porous tissue shrink less than the least porous one's.
TEST(Claims, PoresOfPorousShrinkLessGivesEachVerdict) {
  const std::string s = "apple at", src = "Pores in high-porosity tissues shrink less";
  auto runs = synthetic_healthy();  // 20 %: 0.72 against 5 %: 0.685
  EXPECT_EQ(claim_verdict(runs, s, src), "PASS");
  at03(runs, "apple_porous20_quick").pore_A_norm = 0.60;
  EXPECT_EQ(claim_verdict(runs, s, src), "FAIL");
  for (const char* c : {"apple_porous05_quick", "apple_porous20_quick"})
    at03(runs, c).pore_A_norm_each = spread(0.65, 0.2, 10);  // margin 0.19 against 0.085
  EXPECT_EQ(claim_verdict(runs, s, src), "INCONCLUSIVE");
  runs = synthetic_healthy();
  std::erase_if(runs, [](const CaseRun& c) { return c.name == "apple_porous20_quick"; });
  EXPECT_EQ(claim_verdict(runs, s, src), "NOT APPLICABLE");  // one porosity level only
}

// Claim 4: grape shrinks more than apple, case design by case design.
TEST(Claims, GrapeShrinksMoreGivesEachVerdict) {
  const std::string s = "grape vs apple", src = "Grape cells and pores shrink more";
  auto runs = synthetic_healthy();
  EXPECT_EQ(claim_verdict(runs, s, src), "PASS");
  at03(runs, "grape_porous20_quick").A = 0.715;  // 0.005 below apple's 0.72 ...
  for (const char* c : {"apple_porous20_quick", "grape_porous20_quick"})
    at03(runs, c).cell_norm["A/A0"] = spread(at03(runs, c).A, 0.1, 39);  // ... inside a margin of 0.045
  EXPECT_EQ(claim_verdict(runs, s, src), "INCONCLUSIVE");
  at03(runs, "grape_porous20_quick").A = 0.90;
  EXPECT_EQ(claim_verdict(runs, s, src), "FAIL");
  runs = synthetic_healthy();
  std::erase_if(runs, [](const CaseRun& c) { return c.material == "grape"; });
  EXPECT_EQ(claim_verdict(runs, s, src), "NOT APPLICABLE");
}

// Claim 5: porosity falls, fastest in the least porous tissue.
TEST(Claims, PorosityFallsGivesEachVerdict) {
  const std::string s = "apple at", src = "porosity falls during drying";
  auto runs = synthetic_healthy();  // porosity/porosity0 0.86 in both: the ordering undecided
  EXPECT_EQ(claim_verdict(runs, s, src), "INCONCLUSIVE");
  at03(runs, "apple_porous20_quick").porosity_norm = 0.95;  // falls less at the higher porosity
  EXPECT_EQ(claim_verdict(runs, s, src), "PASS");
  at03(runs, "apple_porous05_quick").porosity_norm = 1.10;  // rises
  EXPECT_EQ(claim_verdict(runs, s, src), "FAIL");
  runs = synthetic_healthy();
  std::erase_if(runs, [](const CaseRun& c) { return c.name == "apple_porous05_quick"; });
  EXPECT_EQ(claim_verdict(runs, s, src), "NOT APPLICABLE");
}

// Claim 6: in the apple dense tissue A, D, P, R and C fall and EL rises.
TEST(Claims, AppleDirectionsGiveEachVerdict) {
  const std::string s = "apple dense tissue", src = "A D P fall during drying";
  auto runs = synthetic_healthy();
  EXPECT_EQ(claim_verdict(runs, s, src), "PASS");
  at03(runs, "apple_dense_quick").cell_norm["R/R0"] = spread(0.93, 0.3, 39);  // R/R0 -0.07, margin 0.097
  EXPECT_EQ(claim_verdict(runs, s, src), "INCONCLUSIVE");
  for (auto& st : runs[0].states) st.EL = 1 - 0.1 * (1 - st.x_nominal);  // elongation falls
  EXPECT_EQ(claim_verdict(runs, s, src), "FAIL");
  runs = synthetic_healthy();
  runs.erase(runs.begin());
  EXPECT_EQ(claim_verdict(runs, s, src), "NOT APPLICABLE");
}

// Claim 7: the perimeter hardly depends on porosity (spread of P/P0 below 0.02).
TEST(Claims, PerimeterIndependentGivesEachVerdict) {
  const std::string s = "apple tissues", src = "Perimeter trends are hardly affected";
  auto runs = synthetic_healthy();  // P/P0 = sqrt(A/A0): 0.806 to 0.849 at 0.3, spread 0.042
  EXPECT_EQ(claim_verdict(runs, s, src), "FAIL");
  for (const char* c : {"apple_dense_quick", "apple_porous05_quick", "apple_porous20_quick"}) at03(runs, c).P = 0.85;
  EXPECT_EQ(claim_verdict(runs, s, src), "PASS");
  at03(runs, "apple_porous20_quick").P = 0.865;  // spread 0.015, 0.005 inside 0.02 ...
  for (const char* c : {"apple_dense_quick", "apple_porous20_quick"})
    at03(runs, c).cell_norm["P/P0"] = spread(at03(runs, c).P, 0.05, 39);  // ... against a margin of 0.023
  EXPECT_EQ(claim_verdict(runs, s, src), "INCONCLUSIVE");
  runs = synthetic_healthy();
  std::erase_if(runs, [](const CaseRun& c) { return c.material == "apple" && c.variant != "dense"; });
  EXPECT_EQ(claim_verdict(runs, s, src), "NOT APPLICABLE");
}

// A profile that ran the tissues at two resolutions compares like with like
// (a porous tissue with the dense one of its own resolution), one row per
// resolution, and the margin is how far the same difference moves between
// them: a shift every tissue shares is not noise on the difference.
TEST(Claims, TwoResolutionsCompareLikeWithLike) {
  const std::string src = "Porosity resists shrinkage";
  const Reference ref = load_reference(source_path("reference_data"));
  auto find = [](const std::vector<CaseRun>& runs, const std::string& name) {
    for (const auto& c : runs)
      if (c.name == name) return c;
    throw std::runtime_error("no case " + name);
  };
  auto at_paper = [](CaseRun c, double shift) {
    c.name.replace(c.name.rfind("_quick"), 6, "_paper");
    c.resolution = "paper";
    for (auto& s : c.states)
      if (s.x_nominal < 1) s.A += shift;
    return c;
  };
  const auto quick = synthetic_healthy();  // apple at 0.3: dense 0.65, porous05 0.685, porous20 0.72
  // Every apple tissue 0.05 higher at paper resolution: the differences (0.035, 0.07) do not move, so
  // they decide; a margin of each tissue's own move (0.05) would leave porous05's undecided.
  auto runs = quick;
  for (const char* n : {"apple_dense_quick", "apple_porous05_quick", "apple_porous20_quick"})
    runs.push_back(at_paper(find(quick, n), 0.05));
  EXPECT_EQ(claim_verdict(runs, "apple tissues at X/X0=0.3 (quick)", src), "PASS");
  EXPECT_EQ(claim_verdict(runs, "apple tissues at X/X0=0.3 (paper)", src), "PASS");
  // The dense tissue alone moves by 0.05: porous05's difference goes from +0.035 to -0.015, inside
  // its move at both resolutions; porous20's (0.07, 0.02) too.
  runs = quick;
  runs.push_back(at_paper(find(quick, "apple_dense_quick"), 0.05));
  for (const char* n : {"apple_porous05_quick", "apple_porous20_quick"}) runs.push_back(at_paper(find(quick, n), 0));
  EXPECT_EQ(claim_verdict(runs, "apple tissues at X/X0=0.3 (quick)", src), "INCONCLUSIVE");
  EXPECT_EQ(claim_verdict(runs, "apple tissues at X/X0=0.3 (paper)", src), "INCONCLUSIVE");
  // Only the dense tissue ran at paper resolution, listed first: the quick porous tissues are still
  // compared with the quick dense one (0.65, not 0.70), the margin is the dense tissue's own move
  // (0.05: porous05 undecided), and no paper row compares nothing.
  runs = quick;
  runs.insert(runs.begin(), at_paper(find(quick, "apple_dense_quick"), 0.05));
  std::string measured;
  int rows = 0;
  for (const auto& c : run_checks(runs, ref, CheckConfig{}))
    if (c.group == "claim" && c.check.find(src) != std::string::npos && c.subject.find("apple") == 0) {
      measured = c.measured, ++rows;
      EXPECT_STREQ(c.verdict.text(), "INCONCLUSIVE") << c.measured;
    }
  EXPECT_EQ(rows, 1);
  EXPECT_NE(measured.find("porous05 0.685 vs dense 0.65 (margin 0.05"), std::string::npos) << measured;
}
