#pragma once
// The text pages of validation.pdf (issue 17 points 5 and 8), laid out by the
// C++: page 1 (verdict by check group, findings, skipped figures), the
// contents with page numbers, and the appendix tables (checks, runs,
// calibration studies). Each
// page is one file data/<name>.dat that reports/text_page.gp draws as it is;
// data/pages.csv lists every page of the PDF in order, text and figures, so
// reports/make_report.sh only calls gnuplot.
#include <string>
#include <utility>
#include <vector>

#include "checks.hpp"
#include "figures/figure_data.hpp"

namespace drycell::validation {

// One row of the verdict by check group (page 1 and group_verdicts.csv).
struct GroupVerdict {
  std::string group;
  bool required = false;
  int checks = 0, pass = 0, fail = 0, inconclusive = 0, not_applicable = 0;
  std::string verdict;  // the worst of the group's checks
};

// What the text pages show; the caller has made every part of it.
struct PagesInput {
  std::string root;      // the project: paths under it are shown relative to it
  std::string data_dir;  // where checks.csv and runs.csv are written
  std::string out_dir;   // where the PNGs are
  std::string profile, description, runs_line;
  std::string made;  // when and from which revision ("2026-12-17 04:05 UTC by git revision ...")
  std::vector<GroupVerdict> groups;
  std::vector<std::string> findings;  // one sentence each
  std::vector<CheckResult> checks;
  std::vector<std::string> runs_header;             // runs.csv's columns
  std::vector<std::vector<std::string>> runs_rows;  // its rows
  // Appendix C, the calibration studies on this machine (calibration_table.hpp);
  // the notes say what is missing or could not be read.
  std::vector<std::string> calibration_header;
  std::vector<std::vector<std::string>> calibration_rows;
  std::vector<std::string> calibration_notes;
  std::vector<Figure> figures;                      // in page order (figures.csv)
  std::vector<std::pair<std::string, std::string>> skipped;  // figures not drawn: name, reason
};

struct TextPageFile {
  std::string name;  // data/<name>.dat
  std::string data;
};
struct ReportPages {
  std::vector<TextPageFile> text;
  std::string list;  // data/pages.csv: name,script,kind (text | figure) in PDF page order
};

// Page numbers: page 1's pages, then the contents' own, then one page per
// figure in figures.csv order, then the appendix; the contents is laid out
// twice, the first time only to count its pages (its length does not depend
// on the numbers).
ReportPages report_pages(const PagesInput& in);
// Writes the page files and pages.csv into dir, removing page files of an earlier report.
void write_pages(const std::string& dir, const ReportPages& pages);

// `path` relative to `root` when it lies under it, else as given.
std::string project_path(const std::string& path, const std::string& root);

}  // namespace drycell::validation
