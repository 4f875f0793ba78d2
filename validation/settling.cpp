#include "validation/settling.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "io/run_folder.hpp"
#include "io/run_tables.hpp"
#include "validation/checks/measures.hpp"

using drycell::validation::measures::fmt;

namespace drycell::validation {
namespace fs = std::filesystem;

void settle_steps(const std::vector<long>& steps, const std::vector<double>& A, SettlingRow& row) {
  const size_t n = std::min(steps.size(), A.size());
  if (n == 0) return;
  row.steps = steps[n - 1];
  row.final_A = A[n - 1];
  if (!std::isfinite(A[n - 1])) {  // no end value: never settled
    for (auto& w : row.within) w = -1;
    return;
  }
  // Walk back from the end to the last sample out of tolerance: the area
  // never leaves it from the next sample on.
  for (size_t t = 0; t < 3; ++t) {
    long from = steps[n - 1];
    for (size_t k = n; k-- > 0;) {
      if (!(std::abs(A[k] - A[n - 1]) <= kSettleTolerances[t])) break;  // NaN is out of tolerance too
      from = steps[k];
    }
    row.within[t] = from;
  }
}

namespace {

// A state's samples: steps from its first sample, mean cell area (m^2).
bool read_series(const std::string& path, std::vector<long>& steps, std::vector<double>& A) {
  if (!fs::exists(path)) return false;
  const CsvTable t(path, series_columns());
  for (size_t k = 0; k < t.rows(); ++k) {
    steps.push_back(std::atol(t.text(k, SeriesCol::step).c_str()));
    A.push_back(t.number(k, SeriesCol::A));
  }
  if (steps.empty()) return false;
  const long s0 = steps.front();  // the step count runs on through the sweep
  for (auto& s : steps) s -= s0;
  return true;
}

}  // namespace

std::vector<SettlingRow> settling_rows(const CaseRun& run) {
  std::vector<SettlingRow> out;
  if (run.folder.empty() || run.states.empty() || run.states.front().x_nominal < 1.0) return out;
  std::vector<long> s;
  std::vector<double> a;
  if (!read_series(run.folder + "/" + state_folder_name(1.0) + "/timeseries.csv", s, a)) return out;
  const double fresh = a.back();
  if (!(fresh > 0)) return out;
  for (const auto& st : run.states) {
    if (st.x_nominal >= 1.0) continue;
    std::vector<long> steps;
    std::vector<double> A;
    if (!read_series(run.folder + "/" + state_folder_name(st.x_nominal) + "/timeseries.csv", steps, A)) continue;
    for (auto& v : A) v /= fresh;
    SettlingRow r;
    r.case_name = run.name, r.material = run.material, r.reading = run.reading;
    r.x_nominal = st.x_nominal, r.equilibrium = st.equilibrium;
    settle_steps(steps, A, r);
    if (st.steps > 0) r.steps = st.steps;  // the state's own count (samples fall every sample_interval)
    out.push_back(r);
  }
  return out;
}

namespace {

std::vector<SettlingRow> tissue_rows(const std::vector<CaseRun>& runs) {
  std::vector<SettlingRow> rows;
  for (const auto& r : runs)
    if (r.scene == "tissue")
      for (auto& s : settling_rows(r)) rows.push_back(s);
  return rows;
}

}  // namespace

std::string settling_md(const std::vector<CaseRun>& runs) {
  const auto rows = tissue_rows(runs);
  if (rows.empty()) return "";
  std::ostringstream o;
  o << "\n## Where each dried state's steps go\n\n"
       "Figure `fig_settling.png`. For every dried tissue state: the steps it took, and the step from which its "
       "mean cell area (over the fresh state's) stayed within 1e-2, 1e-3 and 1e-4 of the value it ended with "
       "(from `timeseries.csv`, one sample every `sample_interval` steps; '-': no finite end value). The steps "
       "after that are spent until the equilibrium criteria (D12: pressure, mass and area windows, wall drift) "
       "are met: what the criteria cost in time, not a change of the answer at that tolerance "
       "(docs/time-to-solution.md).\n\n"
       "| case | reading | X/X0 | steps | within 1e-2 from | within 1e-3 from | within 1e-4 from | steps after 1e-3 | end |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  auto cell = [](long v) { return v < 0 ? std::string("-") : std::to_string(v); };
  std::map<std::string, std::pair<long, long>> by_reading;  // equilibrium states: steps, steps after 1e-3
  for (const auto& r : rows) {
    const bool settled = r.within[1] >= 0 && r.steps > 0;
    const long after = settled ? std::max(0L, r.steps - r.within[1]) : 0;
    o << "| " << r.case_name << " | " << r.reading << " | " << fmt(r.x_nominal) << " | " << r.steps << " | "
      << cell(r.within[0]) << " | " << cell(r.within[1]) << " | " << cell(r.within[2]) << " | "
      << (settled ? fmt(100.0 * double(after) / double(r.steps), 3) + " %" : std::string("-")) << " | "
      << (r.equilibrium ? "equilibrium" : "not at equilibrium") << " |\n";
    if (settled && r.equilibrium) by_reading[r.reading].first += r.steps, by_reading[r.reading].second += after;
  }
  for (const auto& [reading, t] : by_reading)
    o << "\nOver the " << reading << " states at equilibrium, "
      << fmt(t.first > 0 ? 100.0 * double(t.second) / double(t.first) : 0.0, 3) << " % of " << t.first
      << " steps come after the mean area is within 1e-3 of its end value.\n";
  return o.str();
}

// File: block 0 the series table (material x reading: panel 1 apple, 2
// grape; mark 1 prescribed moisture, 2 turgor-controlled), then per series
// its states at equilibrium (steps, steps to within 1e-3 but at least 1,000,
// the first samples', X/X0).
std::optional<Figure> settling_figure(const std::vector<CaseRun>& runs) {
  const auto rows = tissue_rows(runs);
  if (rows.empty()) return std::nullopt;
  Blocks b;
  const char* mats[] = {"apple", "grape"};
  const char* readings[] = {"prescribed_moisture", "turgor_controlled"};
  std::vector<SeriesRow> table;
  int block = 0;
  for (int m = 0; m < 2; ++m)
    for (int k = 0; k < 2; ++k)
      table.push_back({++block, "states", std::string(mats[m]) + (k ? ", turgor-controlled" : ", prescribed moisture"),
                       m + 1, k + 1, m + 1});
  series_block(b, table);
  for (const char* mat : mats)
    for (const char* reading : readings) {
      b.block("steps,within_1e3,x_nominal");
      for (const auto& r : rows)
        if (r.material == mat && r.reading == reading && r.equilibrium && r.steps > 0 && r.within[1] >= 0)
          b.row(double(r.steps), double(std::max(r.within[1], 1000L)), r.x_nominal);
    }
  return Figure{"fig_settling", "settling.gp", "replica", "Where each dried state's steps go", b.str()};
}

}  // namespace drycell::validation
