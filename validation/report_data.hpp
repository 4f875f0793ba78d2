#pragma once
// Writes what the gnuplot report reads (reports/out/<profile>/data/*.csv) and
// the text verdict (summary.md), then calls reports/make_report.sh.
#include <string>
#include <vector>

#include "checks.hpp"
#include "results.hpp"

namespace drycell::validation {

struct ReportOptions {
  std::string root;     // repository root
  std::string out_dir;  // reports/out/<profile>
  std::string profile, description;
  double wall_time = 0;
  std::string accuracy_md;  // the accuracy-cost study's summary section, if the profile ran one
  const Reference* ref = nullptr;  // literature points for the readings figure (none: no points)
  std::string judged_reading = "turgor_controlled";
};

// data/checks.csv: one row per check, in run_checks order.
std::string checks_csv(const std::vector<CheckResult>& cs);

void write_report_data(const std::vector<CaseRun>& runs, const std::vector<CheckResult>& checks,
                       const ReportOptions& opt);
// Returns gnuplot's exit status (0 when the figures were made).
int make_figures(const ReportOptions& opt);

}  // namespace drycell::validation
