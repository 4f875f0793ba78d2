#pragma once
// The validation checks. Each result is PASS, FAIL, INCONCLUSIVE (a claim
// decided by less than the runs' own noise) or NOT APPLICABLE with
// the measured number, what it was compared with, the tolerance and why.
// Each check group or claim is one unit in validation/checks/ (README there).
#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "checks/verdict.hpp"
#include "reference.hpp"
#include "results.hpp"

namespace drycell::validation {

struct CheckResult {
  std::string id, group, check, subject;
  Verdict verdict;
  std::string measured, expected, tolerance, reason;  // as written in checks.csv
  bool required = false;
  std::string case_name;  // the case a per-case check judges (empty for literature and claims)
  double value = NAN;     // the number the verdict rests on, where there is one
};

struct CheckConfig {
  std::set<std::string> required;  // groups whose FAIL fails the profile
  // The drying reading the literature and claim checks judge ([checks]
  // judged_reading of the profile); cases of the other reading are shown
  // beside it and get health checks of their own, not required.
  std::string judged_reading = "turgor_controlled";
  double consistency_tol = 0.03;   // the paper's +-3 %
  double moisture_tol = 0.005;     // |measured - nominal X/X0| (issue 13: +-0.005)
  double endpoint_band = 0.05;     // literature end points stated as "about"
  double nearest_ratio_min = 0.6;  // fluid order: random points give 0.5, a regular fluid 0.8-0.9
  double flat = 0.02;              // a change below this counts as "constant"
  double perimeter_spread = 0.02;  // claim 7: "hardly affected"
  double mass_balance_tol = 1e-9;
  double shape_band = 0.10;        // fresh absolute values stated without uncertainty
};

std::vector<CheckResult> run_checks(const std::vector<CaseRun>& runs, const Reference& ref, const CheckConfig& cfg);
// The check groups a profile's [checks] required may name (cases of the
// other reading get "<group>_other_reading", never required).
const std::vector<std::string>& check_groups();

// A claim's noise margin: twice the combined standard error of the two
// means compared (cells or pores of each tissue: about 95 %), the change of
// the same comparison between two resolutions of the case, or its change
// with the step alone (the step twins, validation/step_twins.hpp),
// whichever is largest. A difference within it decides nothing, and so does
// any difference where none of the three was measured (each term NaN: one
// sample, one resolution, no twin): judge() is then INCONCLUSIVE.
struct Margin {
  double scatter = 0, resolution = 0, step = 0, value = 0;
  bool measured = true;
};
// A term given as NaN was not measured (it adds nothing to the value).
Margin noise_margin(double scatter_a, double scatter_b, double resolution, double step = NAN);
// PASS when excess (the claimed difference, positive when the claim holds)
// is beyond the margin, FAIL when it is beyond it the other way, else
// INCONCLUSIVE; NOT APPLICABLE for NaN.
Verdict judge(double excess, const Margin& m);
// The verdict of several sub-comparisons: any FAIL fails, then any
// INCONCLUSIVE, then any NOT APPLICABLE, else PASS.
Verdict combine(const std::vector<Verdict>& verdicts);

// A metric at moisture x on the case's measured-X/X0 curve (equilibrium
// states): interpolated between the two states around x, or extrapolated
// linearly through the last two when the sweep ends above x (flagged), but
// not further below the last state than the sweep spans (too_far, NaN).
struct EndpointValue {
  double value = NAN, from_x = NAN;
  bool extrapolated = false;
  bool too_far = false;  // x lies further below the last state than the sweep spans
};
EndpointValue value_at_moisture(const CaseRun& c, const std::function<double(const StateRow&)>& m, double x);

// Direction of a change over drying: "decreasing", "increasing" or "constant".
std::string direction(double change, double flat);
// Does a model direction satisfy a literature statement such as
// "slightly decreasing" or "constant (shape unchanged)"?
bool direction_matches(const std::string& literature, const std::string& model);

}  // namespace drycell::validation
