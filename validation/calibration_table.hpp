#pragma once
// Which conclusions rest on which calibration (issue 13 point 6): the
// sensitivity tables of the calibration studies (studies/calibration_*.toml)
// that have been run on this machine, for the report. A study is run apart
// (drycell-study, hours for the tissues); the report shows what it finds
// under ROOT/runs/studies/calibration*/report/sensitivity.csv, with the
// program revision its runs were made by, and says so when there is none.
#include <string>
#include <vector>

namespace drycell::validation {

struct CalibrationRow {
  std::string study, revision;            // study folder name; git revision of its runs ("" if unknown)
  std::string material, level, parameter, output;
  double base_value = 0, low_value = 0, high_value = 0;  // the varied constant; NaN where a side was not run
  double y_base = 0, y_low = 0, y_high = 0;              // the output at each
};

struct CalibrationTable {
  std::vector<CalibrationRow> rows;
  std::vector<std::string> unreadable;  // "<file>: <reason>", one per study that could not be read
};

// Reads every ROOT/runs/studies/calibration*/report/sensitivity.csv, studies
// in name order. A malformed file is listed in `unreadable`, never fatal: the
// validation report does not depend on it.
CalibrationTable read_calibration_studies(const std::string& root);

// data/calibration.csv and the summary.md section; the PDF's appendix takes
// its header and rows as text.
std::string calibration_csv(const CalibrationTable& t);
std::string calibration_md(const CalibrationTable& t);
// What the table is, or that there is none and how to make one: the same
// sentence heads the summary.md section and the PDF's appendix.
std::string calibration_note(const CalibrationTable& t);
std::vector<std::string> calibration_header();
std::vector<std::vector<std::string>> calibration_text_rows(const CalibrationTable& t);

}  // namespace drycell::validation
