#pragma once
// The validation checks. Each result is PASS, FAIL or NOT APPLICABLE with
// the measured number, what it was compared with, the tolerance and why.
#include <set>
#include <string>
#include <vector>

#include "reference.hpp"
#include "results.hpp"

namespace drycell::validation {

struct CheckResult {
  std::string id, group, check, subject, verdict, measured, expected, tolerance, reason;
  bool required = false;
};

struct CheckConfig {
  std::set<std::string> required;  // groups whose FAIL fails the profile
  double consistency_tol = 0.03;   // the paper's +-3 %
  double moisture_tol = 0.05;      // |measured - nominal X/X0|
  double flat = 0.02;              // a change below this counts as "constant"
  double perimeter_spread = 0.02;  // claim 7: "hardly affected"
  double mass_balance_tol = 1e-9;
  double shape_band = 0.10;        // fresh absolute values stated without uncertainty
};

std::vector<CheckResult> run_checks(const std::vector<CaseRun>& runs, const Reference& ref, const CheckConfig& cfg);

// Direction of a change over drying: "decreasing", "increasing" or "constant".
std::string direction(double change, double flat);
// Does a model direction satisfy a literature statement such as
// "slightly decreasing" or "constant (shape unchanged)"?
bool direction_matches(const std::string& literature, const std::string& model);

}  // namespace drycell::validation
