// The study report's verdicts on synthetic ensembles (no simulation): each
// claim can come out PASS, FAIL and INCONCLUSIVE, next to its single-layout
// verdict, and the sensitivities are the stated finite differences.
#include <gtest/gtest.h>

#include <cmath>

#include "validation/study/report.hpp"

namespace drycell::study {
namespace {
using validation::CaseRun;
using validation::StateRow;

struct LevelData {
  std::string name;
  int removed;
  std::vector<double> A, pore, porosity;  // one per layout, at X/X0 = 0.3
};

struct Synthetic {
  Plan plan;
  std::vector<CaseRun> runs;
};

Synthetic make(const std::vector<LevelData>& levels) {
  Synthetic s;
  s.plan.materials = {"apple"};
  s.plan.base_resolution = {6};
  for (const auto& l : levels)
    for (size_t k = 0; k < l.A.size(); ++k) {
      PlannedRun r;
      r.material = "apple", r.level = l.name, r.removed = l.removed, r.layout = static_cast<int>(k), r.resolution = 6;
      r.name = "apple_" + l.name + "_L" + std::to_string(k) + "_k6";
      s.plan.runs.push_back(r);
      CaseRun c;
      StateRow fresh, dry;
      fresh.x_nominal = fresh.x_measured = 1.0;
      fresh.A = fresh.P = fresh.porosity_norm = fresh.pore_A_norm = 1.0;
      dry.x_nominal = 0.3, dry.x_measured = 0.31;
      dry.A = l.A[k], dry.P = 0.7;
      dry.pore_A_norm = l.removed ? l.pore[k] : NAN;
      dry.porosity_norm = l.removed ? l.porosity[k] : NAN;
      fresh.equilibrium = dry.equilibrium = true;
      c.states = {fresh, dry};
      s.runs.push_back(c);
    }
  return s;
}

const ClaimVerdict& claim(const std::vector<ClaimVerdict>& v, int id) {
  for (const auto& c : v)
    if (c.claim == id) return c;
  throw std::runtime_error("no claim " + std::to_string(id));
}

const std::vector<double> kNaN3 = {NAN, NAN, NAN};

TEST(StudyReport, Claim1PassFailInconclusive) {
  auto verdicts = [](std::vector<double> porous_A) {
    const auto s = make({{"dense", 0, {0.40}, {NAN}, {NAN}}, {"p10", 4, porous_A, {0.5, 0.5, 0.5}, {0.9, 0.9, 0.9}}});
    return claim(judge_claims(s.plan, s.runs), 1);
  };
  const auto pass = verdicts({0.45, 0.46, 0.44});
  EXPECT_EQ(pass.verdict, "PASS");
  EXPECT_EQ(pass.single_layout, "PASS");
  ASSERT_EQ(pass.parts.size(), 1u);
  EXPECT_LT(pass.parts[0].p, 0.05);
  EXPECT_GT(pass.parts[0].cohen_d, 0);
  EXPECT_DOUBLE_EQ(pass.x_nominal, 0.3);
  EXPECT_EQ(verdicts({0.35, 0.36, 0.34}).verdict, "FAIL");
  // A wide scatter: the first layout alone says FAIL; the ensemble cannot tell.
  const auto unclear = verdicts({0.30, 0.50, 0.42});
  EXPECT_EQ(unclear.verdict, "INCONCLUSIVE");
  EXPECT_GE(unclear.parts[0].p, 0.05);
  EXPECT_EQ(unclear.single_layout, "FAIL");
}

TEST(StudyReport, Claim3PassFailInconclusive) {
  auto verdict3 = [](std::vector<double> lo, std::vector<double> hi) {
    const auto s = make({{"p05", 2, {0.4, 0.4, 0.4}, lo, {0.9, 0.9, 0.9}}, {"p20", 7, {0.4, 0.4, 0.4}, hi, {0.9, 0.9, 0.9}}});
    return claim(judge_claims(s.plan, s.runs), 3).verdict;
  };
  EXPECT_EQ(verdict3({0.50, 0.51, 0.49}, {0.60, 0.61, 0.59}), "PASS");
  EXPECT_EQ(verdict3({0.60, 0.61, 0.59}, {0.50, 0.51, 0.49}), "FAIL");
  EXPECT_EQ(verdict3({0.40, 0.60, 0.52}, {0.55, 0.45, 0.60}), "INCONCLUSIVE");
  // The first layouts alone: p20 0.60 against p05 0.50, PASS; reversed, FAIL.
  const auto s = make({{"p05", 2, {0.4, 0.4}, {0.50, 0.60}, {0.9, 0.9}}, {"p20", 7, {0.4, 0.4}, {0.60, 0.45}, {0.9, 0.9}}});
  EXPECT_EQ(claim(judge_claims(s.plan, s.runs), 3).single_layout, "PASS");
  const auto r = make({{"p05", 2, {0.4, 0.4}, {0.60, 0.45}, {0.9, 0.9}}, {"p20", 7, {0.4, 0.4}, {0.50, 0.60}, {0.9, 0.9}}});
  EXPECT_EQ(claim(judge_claims(r.plan, r.runs), 3).single_layout, "FAIL");
  // One porous level only: claim 3 (and 5) do not apply, by the ensemble or the first layout.
  const auto one = make({{"dense", 0, {0.4}, {NAN}, {NAN}}, {"p05", 2, {0.4, 0.41}, {0.5, 0.6}, {0.9, 0.8}}});
  for (int id : {3, 5}) {
    EXPECT_EQ(claim(judge_claims(one.plan, one.runs), id).verdict, "NOT APPLICABLE") << "claim " << id;
    EXPECT_EQ(claim(judge_claims(one.plan, one.runs), id).single_layout, "NOT APPLICABLE") << "claim " << id;
  }
  // One level only: claim 1 has nothing to compare.
  const auto alone = make({{"dense", 0, {0.4, 0.41}, {NAN, NAN}, {NAN, NAN}}});
  EXPECT_EQ(claim(judge_claims(alone.plan, alone.runs), 1).verdict, "NOT APPLICABLE");
  EXPECT_EQ(claim(judge_claims(alone.plan, alone.runs), 1).single_layout, "NOT APPLICABLE");
}

TEST(StudyReport, Claim5PassFailInconclusive) {
  auto verdict5 = [](std::vector<double> lo, std::vector<double> hi) {
    const auto s = make({{"p05", 2, {0.4, 0.4, 0.4}, {0.5, 0.5, 0.5}, lo}, {"p20", 7, {0.4, 0.4, 0.4}, {0.5, 0.5, 0.5}, hi}});
    return claim(judge_claims(s.plan, s.runs), 5);
  };
  const auto pass = verdict5({0.80, 0.81, 0.79}, {0.90, 0.91, 0.89});
  EXPECT_EQ(pass.verdict, "PASS");
  EXPECT_EQ(pass.single_layout, "PASS");
  EXPECT_EQ(pass.parts.size(), 3u);  // each level below 1, and the least porous lowest
  const auto fail = verdict5({0.95, 0.96, 0.94}, {0.85, 0.86, 0.84});
  EXPECT_EQ(fail.verdict, "FAIL");
  EXPECT_EQ(fail.single_layout, "FAIL");
  // Porosity rising above 1 is a FAIL too.
  EXPECT_EQ(verdict5({1.10, 1.11, 1.09}, {1.20, 1.21, 1.19}).verdict, "FAIL");
  EXPECT_EQ(verdict5({0.70, 0.99, 0.85}, {0.95, 0.70, 0.90}).verdict, "INCONCLUSIVE");
}

TEST(StudyReport, CombineRule) {
  Comparison p, f, i;
  p.verdict = "PASS", f.verdict = "FAIL", i.verdict = "INCONCLUSIVE";
  EXPECT_EQ(combine({p, p}), "PASS");
  EXPECT_EQ(combine({p, i}), "INCONCLUSIVE");
  EXPECT_EQ(combine({p, i, f}), "FAIL");
  EXPECT_EQ(combine({}), "INCONCLUSIVE");
}

TEST(StudyReport, ElasticityDifferences) {
  std::string m;
  EXPECT_NEAR(elasticity(10, 2, 8, 1.8, 12, 2.4, m), ((2.4 - 1.8) / 2) / (4.0 / 10), 1e-14);
  EXPECT_EQ(m, "central");
  EXPECT_NEAR(elasticity(10, 2, NAN, NAN, 12, 2.4, m), (0.4 / 2) / (2.0 / 10), 1e-14);
  EXPECT_EQ(m, "forward");
  EXPECT_NEAR(elasticity(10, 2, 8, 1.8, NAN, NAN, m), (0.2 / 2) / (2.0 / 10), 1e-14);
  EXPECT_EQ(m, "backward");
  EXPECT_TRUE(std::isnan(elasticity(10, 2, NAN, NAN, NAN, NAN, m)));
  EXPECT_EQ(m, "none");
}

TEST(StudyReport, SensitivityOfAParameterAxis) {
  auto s = make({{"p10", 4, {0.50, 0.52}, {0.5, 0.5}, {0.9, 0.9}}});
  s.plan.spec.parameters = {ParameterAxis{"k_wc", {30000}, {}}};
  s.plan.spec.sensitivity_layouts = 2;
  // The k_wc = 3e4 runs on both layouts: A 0.45 and 0.47 (mean 0.46 against 0.51).
  for (int k = 0; k < 2; ++k) {
    PlannedRun r = s.plan.runs[k];
    r.parameter = "k_wc", r.value = 30000, r.base_value = 40000, r.ensemble = false;
    s.plan.runs.push_back(r);
    CaseRun c = s.runs[k];
    c.states[1].A = k == 0 ? 0.45 : 0.47;
    s.runs.push_back(c);
  }
  const auto sens = sensitivities(s.plan, s.runs);
  const Sensitivity* a = nullptr;
  for (const auto& e : sens)
    if (e.parameter == "k_wc" && e.output == "A/A0") a = &e;
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->method, "backward");
  EXPECT_EQ(a->layouts, 2);
  EXPECT_NEAR(a->elasticity, ((0.51 - 0.46) / 0.51) / (10000.0 / 40000), 1e-12);
}

}  // namespace
}  // namespace drycell::study
