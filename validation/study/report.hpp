#pragma once
// What a study reports, from its run folders only (it never re-simulates):
//   ensemble.csv     per material, resolution, porosity level and dryness state: the ensemble
//                    mean of X/X0 measured, A/A0, P/P0, porosity/porosity0 and pore A/A0 with
//                    95 % Student-t confidence half-widths
//   claims.csv       the paper's claims 1, 3 and 5 by Welch's t-test (p, Cohen's d, verdict)
//                    next to the single-layout verdict (layout 0 of each level, the rule of
//                    validation/checks.cpp)
//   sensitivity.csv  normalised elasticities (dy/y)/(dp/p) of A/A0, P/P0 and porosity/porosity0
//                    at the driest state to each varied parameter, largest first (tornado)
//   summary.md       the same in words
// docs/studies.md states every test and rule.
#include <string>
#include <vector>

#include "plan.hpp"
#include "validation/results.hpp"

namespace drycell::study {

// One claim comparison: group b against group a on one metric at one state.
struct Comparison {
  int claim = 0;
  std::string material, metric, group_a, group_b;
  int resolution = 0, expected = 1;  // expected sign of mean(b) - mean(a)
  double x_nominal = 0;
  std::vector<double> a, b;
  std::string verdict;  // filled by judge()
  double diff = 0, t = 0, df = 0, p = 0, cohen_d = 0;
};

struct ClaimVerdict {
  int claim = 0;
  std::string material;
  int resolution = 0;
  double x_nominal = 0;
  std::string verdict, single_layout;  // PASS, FAIL, INCONCLUSIVE / NOT APPLICABLE
  std::vector<Comparison> parts;
};

// runs[k] is the result of plan.runs[k] (read_results; empty states if it failed).
std::vector<ClaimVerdict> judge_claims(const Plan& plan, const std::vector<validation::CaseRun>& runs);
// All parts PASS: PASS; any FAIL: FAIL; otherwise INCONCLUSIVE (also with no parts).
std::string combine(const std::vector<Comparison>& parts);

struct Sensitivity {
  std::string material, level, parameter, output, method;  // method: central | forward | backward
  double base_value = 0, low_value = 0, high_value = 0;
  double y_base = 0, y_low = 0, y_high = 0, elasticity = 0;
  int layouts = 0;
};
std::vector<Sensitivity> sensitivities(const Plan& plan, const std::vector<validation::CaseRun>& runs);
// From the values at p0 and its neighbours (NaN where a side is missing).
double elasticity(double p0, double y0, double p_low, double y_low, double p_high, double y_high, std::string& method);

// Writes OUT/ensemble.csv, claims.csv, sensitivity.csv and summary.md, and
// the figures' data files with their list figures.csv (study/figures.hpp).
void write_report(const Plan& plan, const std::vector<validation::CaseRun>& runs, const std::string& out_dir);

}  // namespace drycell::study
