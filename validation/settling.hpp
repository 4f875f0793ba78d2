#pragma once
// Where a dried state's steps go (issue 14): from each state's
// timeseries.csv, how many steps it took before its mean cell area stayed
// within a tolerance of the value it ended with. A state whose area is
// settled long before its equilibrium criteria (D12) are met spends its
// steps certifying, not moving: what the criteria cost in time.
#include <optional>
#include <string>
#include <vector>

#include "validation/figures/figure_data.hpp"
#include "validation/results.hpp"

namespace drycell::validation {

// The tolerances reported, on the mean cell area over the fresh state's (an
// A/A0 difference).
inline constexpr double kSettleTolerances[] = {1e-2, 1e-3, 1e-4};

struct SettlingRow {
  std::string case_name, material, reading;
  double x_nominal = 0;
  long steps = 0;               // the state's steps (settle_steps: the last sample's)
  long within[3] = {0, 0, 0};   // steps into the state from which it stays within kSettleTolerances[k]; -1 never
  double final_A = 0;           // mean cell area at the state's end over the fresh one
  bool equilibrium = false;
};

// One row per dried state of `run` with a timeseries (the fresh state's last
// sample is the reference): within[t] is the first sample's step from which
// every later |A_j - A_end| / A_fresh is at most kSettleTolerances[t].
std::vector<SettlingRow> settling_rows(const CaseRun& run);

// The same from the samples themselves (steps from the state's start, mean
// areas over the fresh mean area): the rule, for tests and for the rows.
void settle_steps(const std::vector<long>& steps, const std::vector<double>& A, SettlingRow& row);

// summary.md's table, over the tissue cases (empty when none has samples).
std::string settling_md(const std::vector<CaseRun>& runs);

// Steps taken against steps to within 1e-3, per state, apple and grape
// panels (reports/settling.gp).
std::optional<Figure> settling_figure(const std::vector<CaseRun>& runs);

}  // namespace drycell::validation
