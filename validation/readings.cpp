#include "readings.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "checks.hpp"

namespace drycell::validation {

namespace {

const char* kMaterials[] = {"apple", "grape"};
const char* kScenes[] = {"single_cell", "tissue"};
const char* kReadings[] = {"turgor_controlled", "prescribed_moisture"};

// A dense tissue has no pore in its fresh state (porous ones report one).
bool dense(const CaseRun& r) {
  if (r.states.empty()) return false;
  const double p = r.states.front().porosity;
  return !std::isfinite(p) || p <= 1e-12;
}

std::string title(const std::string& material, const std::string& scene, const std::string& reading) {
  return material + (scene == "tissue" ? " dense tissue" : " single cell") +
         (reading == "turgor_controlled" ? " - turgor-controlled" : " - prescribed moisture");
}

std::string fmt(double v, int p = 3) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(p) << v;
  return o.str();
}

}  // namespace

std::vector<ReadingSeries> reading_series(const std::vector<CaseRun>& runs) {
  std::vector<ReadingSeries> out;
  for (const char* mat : kMaterials)
    for (const char* scene : kScenes)
      for (const char* reading : kReadings) {
        ReadingSeries s{mat, scene, reading, {}, {}, 0, 0};
        for (const auto& r : runs) {
          if (r.material != mat || r.scene != scene || r.reading != reading) continue;
          if (std::string(scene) == "tissue" && !dense(r)) continue;
          s.cases.push_back(r.name);
          for (const auto& st : r.states) {
            if (!st.equilibrium) continue;
            if (st.x_nominal < 1.0) s.worst_moisture = std::max(s.worst_moisture, std::abs(st.x_measured - st.x_nominal));
            if (std::isfinite(st.consistency))
              s.worst_consistency = std::max(s.worst_consistency, std::abs(st.consistency));
            // The turgor single cells are one case per dried state, each
            // with its own fresh state: one fresh row is enough.
            const bool dup = std::any_of(s.rows.begin(), s.rows.end(),
                                         [&](const StateRow& q) { return q.x_nominal == st.x_nominal; });
            if (!dup) s.rows.push_back(st);
          }
        }
        if (s.cases.empty()) continue;
        std::sort(s.rows.begin(), s.rows.end(),
                  [](const StateRow& a, const StateRow& b) { return a.x_measured > b.x_measured; });
        out.push_back(std::move(s));
      }
  return out;
}

std::string readings_data(const std::vector<CaseRun>& runs, const Reference& ref) {
  const auto series = reading_series(runs);
  std::ostringstream o;
  o << std::setprecision(8);
  bool first = true;
  auto head = [&](const std::string& t) {
    if (!first) o << "\n\n";
    first = false;
    o << "\"" << t << "\",x_measured,A_over_A0,P_over_P0,x_nominal\n";
  };
  for (const char* mat : kMaterials) {
    for (const char* scene : kScenes)
      for (const char* reading : kReadings) {
        head(title(mat, scene, reading));
        const auto it = std::find_if(series.begin(), series.end(), [&](const ReadingSeries& s) {
          return s.material == mat && s.scene == scene && s.reading == reading;
        });
        if (it == series.end() || it->rows.empty()) {
          o << "NaN,NaN,NaN,NaN,NaN\n";
          continue;
        }
        for (const auto& r : it->rows) o << "x," << r.x_measured << "," << r.A << "," << r.P << "," << r.x_nominal << "\n";
      }
    std::string sources;
    for (const auto& p : ref.points)
      if (p.material == mat && p.quantity == "A/A0" && sources.find(p.source) == std::string::npos)
        sources += (sources.empty() ? "" : " ") + p.source;
    head(std::string(mat) + " cells - literature" + (sources.empty() ? " (none)" : " (" + sources + ")"));
    int n = 0;
    for (const auto& p : ref.points)
      if (p.material == mat && p.quantity == "A/A0") o << "x," << p.x << "," << p.value << ",NaN," << p.x << "\n", ++n;
    if (n == 0) o << "NaN,NaN,NaN,NaN,NaN\n";
  }
  return o.str();
}

std::string readings_md(const std::vector<CaseRun>& runs, const Reference& ref, const std::string& judged_reading) {
  const auto series = reading_series(runs);
  std::ostringstream o;
  o << "\n## The two drying readings\n\n"
    << "Figure `fig_readings.png`: A/A0 against the measured X/X0 (fluid mass over fresh fluid mass) of the single "
       "cells and the dense tissues under both readings, with the literature's points. This profile's literature and "
       "claim checks judge the `"
    << judged_reading << "` reading.\n\n"
    << "| series | cases | driest state reached at equilibrium: measured X/X0 (nominal) | A/A0 | P/P0 | worst "
       "moisture error | worst consistency |\n|---|---|---|---|---|---|---|\n";
  for (const auto& s : series) {
    const StateRow* d = s.driest();
    std::string cases;
    for (const auto& c : s.cases) cases += (cases.empty() ? "" : ", ") + c;
    o << "| " << title(s.material, s.scene, s.reading) << " | " << cases << " | "
      << (d ? fmt(d->x_measured) + " (" + fmt(d->x_nominal, 2) + ")" : "none") << " | " << (d ? fmt(d->A) : "-")
      << " | " << (d ? fmt(d->P) : "-") << " | " << fmt(s.worst_moisture, 4) << " | "
      << fmt(100 * s.worst_consistency, 1) << " % |\n";
  }
  o << "\n**Which reading the evidence supports.** " << readings_finding(runs, ref) << "\n";
  return o.str();
}

std::string readings_finding(const std::vector<CaseRun>& runs, const Reference& ref) {
  const auto series = reading_series(runs);
  std::ostringstream o;
  // The sentence, from the numbers of the readings table.
  double turgor_lowest = 1, turgor_moist = 0, pm_lowest = 1, pm_moist = 0, pm_cons = 0, pm_cons_at = NAN;
  bool have_t = false, have_p = false;
  int pm_unmeasured = 0;  // states whose consistency could not be measured (NaN): not "within" anything
  for (const auto& s : series) {
    const StateRow* d = s.driest();
    if (!d) continue;
    if (s.reading == "turgor_controlled") {
      have_t = true;
      turgor_lowest = std::min(turgor_lowest, d->x_measured), turgor_moist = std::max(turgor_moist, s.worst_moisture);
    } else {
      have_p = true;
      pm_lowest = std::min(pm_lowest, d->x_measured), pm_moist = std::max(pm_moist, s.worst_moisture);
      pm_cons = std::max(pm_cons, s.worst_consistency);
      for (const auto& r : s.rows) {  // the wettest state past the paper's 3 %
        if (!std::isfinite(r.consistency)) ++pm_unmeasured;
        if (std::abs(r.consistency) > CheckConfig{}.consistency_tol && !(r.x_measured <= pm_cons_at))
          pm_cons_at = r.x_measured;
      }
    }
  }
  std::string lit;
  for (const auto& p : ref.points)
    if (p.quantity == "A/A0")
      lit += (lit.empty() ? "" : "; ") + p.material + " A/A0 " + fmt(p.value, 2) + " at X/X0 " + fmt(p.x, 2) + " (" +
             p.source + ")";
  o << "The paper's text makes X/X0 an input (\"a moisture content-based "
       "simulation approach\", the wall mass set for \"the particular dryness state\", dried cells with \"turgor "
       "loss\" and \"wrinkling\"), which is the prescribed-moisture reading";
  if (have_t)
    o << "; the turgor-controlled cells keep more water than their label (worst " << fmt(turgor_moist, 3)
      << " of X/X0 above nominal) and their driest state holds measured X/X0 " << fmt(turgor_lowest);
  if (have_p) o << ", while the prescribed-moisture cells hold their X/X0 to " << fmt(pm_moist, 4);
  o << ".";
  if (!lit.empty())
    o << " The literature's cells shrink far (" << lit << ")"
      << (have_t ? ": at the moisture the turgor-controlled reading holds they cannot be compared with it" : "")
      << ".";
  if (have_p && std::isfinite(pm_cons_at))
    o << " The prescribed-moisture runs reach measured X/X0 " << fmt(pm_lowest) << ", but their SPH consistency error "
      << "exceeds the paper's 3 % from measured X/X0 " << fmt(pm_cons_at, 2) << " down (worst " << fmt(100 * pm_cons, 1)
      << " %): their dry states are not yet numerically sound (docs/consistency.md).";
  else if (have_p && pm_unmeasured > 0)
    o << " The prescribed-moisture runs reach measured X/X0 " << fmt(pm_lowest)
      << " with the SPH consistency error within the paper's 3 % wherever it could be measured (worst "
      << fmt(100 * pm_cons, 1) << " %); in " << pm_unmeasured << " state(s) it could not be.";
  else if (have_p)
    o << " The prescribed-moisture runs reach measured X/X0 " << fmt(pm_lowest)
      << " with the SPH consistency error within the paper's 3 % at every state (worst " << fmt(100 * pm_cons, 1)
      << " %).";
  return o.str();
}

}  // namespace drycell::validation
