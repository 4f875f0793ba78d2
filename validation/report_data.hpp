#pragma once
// Writes what the gnuplot report reads (reports/out/<profile>/data/: the
// tables, one data file per figure and the figure list figures.csv, the text
// pages and the page list pages.csv: report_pages.hpp) and the text verdict
// (summary.md), then calls reports/make_report.sh.
#include <string>
#include <vector>

#include "checks.hpp"
#include "figures/figure_data.hpp"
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
  std::vector<Figure> extra_figures;  // the accuracy study's, drawn after the stability map
  std::string drycell;  // the program the profile ran: other profiles' rows made by another are flagged stale
};

// data/checks.csv: one row per check, in run_checks order.
std::string checks_csv(const std::vector<CheckResult>& cs);

// data/group_verdicts.csv: one row per check group (in check order) with its
// counts per verdict, whether it is required, and the group's worst verdict.
std::string group_verdicts_csv(const std::vector<CheckResult>& cs);
// data/fig_verdict_matrix.dat (case,group,verdict): the worst verdict of each case
// and group; checks without a case (literature, claims) under one row.
std::string verdict_matrix_csv(const std::vector<CheckResult>& cs);
// data/findings.txt: the report's first page in plain sentences with their
// numbers, one per line (verdict, literature groups, claims, readings).
std::string findings_txt(const std::vector<CaseRun>& runs, const std::vector<CheckResult>& cs, const Reference& ref);

void write_report_data(const std::vector<CaseRun>& runs, const std::vector<CheckResult>& checks,
                       const ReportOptions& opt);
// Returns gnuplot's exit status (0 when the figures were made).
int make_figures(const ReportOptions& opt);

}  // namespace drycell::validation
