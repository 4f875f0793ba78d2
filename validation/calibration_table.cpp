#include "calibration_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fccp.hpp"

namespace drycell::validation {
namespace fs = std::filesystem;

namespace {

// An empty cell (a parameter varied to one side only) reads as NaN.
double number(const std::string& s, const std::string& file, const std::string& column) {
  if (s.empty() || s == "nan") return NAN;
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size()) throw std::runtime_error(file + ": column " + column + ": '" + s + "' is not a number");
  return v;
}

// The revision the study's runs were made by: the first run's first state.
std::string runs_revision(const fs::path& study) {
  const fs::path runs = study / "runs";
  if (!fs::is_directory(runs)) return "";
  std::vector<fs::path> dirs;
  for (const auto& d : fs::directory_iterator(runs))
    if (d.is_directory()) dirs.push_back(d.path());
  std::sort(dirs.begin(), dirs.end());
  for (const auto& d : dirs) {
    std::ifstream f(d / "state_1.00" / "summary.json");
    if (!f) continue;
    try {
      const auto j = nlohmann::json::parse(f);
      if (j.contains("git_revision") && j["git_revision"].is_string()) return j["git_revision"].get<std::string>();
    } catch (const nlohmann::json::exception&) {
    }
  }
  return "";
}

std::string g4(double v) {
  if (std::isnan(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string shift(double y, double base) {
  if (std::isnan(y) || std::isnan(base)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.4f (%+.4f)", y, y - base);
  return b;
}

}  // namespace

CalibrationTable read_calibration_studies(const std::string& root) {
  CalibrationTable t;
  const fs::path all = fs::path(root) / "runs" / "studies";
  if (!fs::is_directory(all)) return t;
  std::vector<fs::path> studies;
  for (const auto& d : fs::directory_iterator(all))
    if (d.is_directory() && d.path().filename().string().rfind("calibration", 0) == 0) studies.push_back(d.path());
  std::sort(studies.begin(), studies.end());
  for (const auto& study : studies) {
    const fs::path file = study / "report" / "sensitivity.csv";
    if (!fs::exists(file)) continue;  // planned or running, no report yet
    std::vector<CalibrationRow> rows;
    try {
      io::CSVReader<10, io::trim_chars<' '>, io::no_quote_escape<','>> in(file.string());
      in.read_header(io::ignore_extra_column, "material", "level", "parameter", "output", "base_value", "low_value",
                     "high_value", "y_base", "y_low", "y_high");
      CalibrationRow r;
      std::string bv, lv, hv, yb, yl, yh;
      const std::string f = file.string();
      while (in.read_row(r.material, r.level, r.parameter, r.output, bv, lv, hv, yb, yl, yh)) {
        r.study = study.filename().string();
        r.base_value = number(bv, f, "base_value"), r.low_value = number(lv, f, "low_value");
        r.high_value = number(hv, f, "high_value"), r.y_base = number(yb, f, "y_base");
        r.y_low = number(yl, f, "y_low"), r.y_high = number(yh, f, "y_high");
        rows.push_back(r);
      }
    } catch (const std::exception& e) {
      t.unreadable.push_back(file.string() + ": " + e.what());
      continue;
    }
    const std::string rev = runs_revision(study);
    for (auto& r : rows) r.revision = rev;
    t.rows.insert(t.rows.end(), rows.begin(), rows.end());
  }
  return t;
}

std::string calibration_csv(const CalibrationTable& t) {
  std::ostringstream o;
  o << std::setprecision(8);
  o << "study,revision,material,level,parameter,output,base_value,low_value,high_value,y_base,y_low,y_high\n";
  for (const auto& r : t.rows)
    o << r.study << "," << r.revision << "," << r.material << "," << r.level << "," << r.parameter << "," << r.output
      << "," << r.base_value << "," << r.low_value << "," << r.high_value << "," << r.y_base << "," << r.y_low << ","
      << r.y_high << "\n";
  return o.str();
}

std::vector<std::string> calibration_header() {
  return {"study", "material", "level", "varied", "output", "values low / base / high", "at base", "low (shift)",
          "high (shift)"};
}

std::vector<std::vector<std::string>> calibration_text_rows(const CalibrationTable& t) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : t.rows)
    rows.push_back({r.study + (r.revision.empty() ? "" : " @" + r.revision.substr(0, 12)), r.material, r.level,
                    r.parameter, r.output, g4(r.low_value) + " / " + g4(r.base_value) + " / " + g4(r.high_value),
                    g4(r.y_base), shift(r.y_low, r.y_base), shift(r.y_high, r.y_base)});
  return rows;
}

std::string calibration_note(const CalibrationTable& t) {
  if (t.rows.empty())
    return "No calibration study has been run on this machine. drycell-study studies/calibration_cells.toml "
           "(single cells, minutes) or studies/calibration_tissues.toml (tissues, hours) writes one; "
           "docs/calibration.md holds the measured tables.";
  return "How the metrics move with the constants the paper leaves open (issue 13 point 6, docs/calibration.md), "
         "one varied at a time, at each study's driest state, from the calibration studies under runs/studies/ on "
         "this machine; @ the revision their runs were made by (make validate does not re-run a study).";
}

std::string calibration_md(const CalibrationTable& t) {
  std::ostringstream o;
  o << "\n## Calibration sensitivity\n\n" << calibration_note(t) << "\n\n";
  for (const auto& u : t.unreadable) o << "Not shown (could not be read): " << u << "\n\n";
  if (t.rows.empty()) return o.str();
  const auto head = calibration_header();
  o << "|";
  for (const auto& h : head) o << " " << h << " |";
  o << "\n|";
  for (std::size_t i = 0; i < head.size(); ++i) o << "---|";
  o << "\n";
  for (const auto& r : calibration_text_rows(t)) {
    o << "|";
    for (const auto& c : r) o << " " << c << " |";
    o << "\n";
  }
  return o.str();
}

}  // namespace drycell::validation
