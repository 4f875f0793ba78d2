// The stability map (reports/stability.gp): for every tissue sweep the lowest
// X/X0 reached in order with equilibrium and no instability.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "report_figures.hpp"
#include "series.hpp"
#include "validation/checks/case_set.hpp"
#include "validation/runner.hpp"
#include "validation/step_twins.hpp"

namespace drycell::validation {
namespace fs = std::filesystem;

Reach reach_of(const CaseRun& r) {
  Reach a;
  // The lowest state the run was to reach (its case's states down to the
  // profile's lowest_state), not only those it got to: a sweep that stopped
  // at 0.05 on its way to 0.01 shows the gap.
  for (const double x : r.planned_states) a.lowest_listed = std::min(a.lowest_listed, x);
  for (const auto& s : r.states) a.lowest_listed = std::min(a.lowest_listed, s.x_nominal);
  bool ok = true;
  for (const auto& s : r.states) {
    if (ok && s.equilibrium && s.stop_reason != "unstable") { a.lowest_ok = s.x_nominal; continue; }
    if (ok) a.first_fail = s.x_nominal, a.why = s.stop_reason + (s.diagnostic.empty() ? "" : ": " + s.diagnostic);
    ok = false;
  }
  return a;
}

namespace {

// The summary.json that names the folder's case file: the sweep's, or while
// the sweep still runs (no sweep summary yet) its first state's.
fs::path summary_of(const fs::path& dir) {
  if (fs::exists(dir / "summary.json")) return dir / "summary.json";
  std::vector<fs::path> states;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && fs::exists(e.path() / "summary.json")) states.push_back(e.path() / "summary.json");
  std::sort(states.begin(), states.end());
  return states.empty() ? fs::path() : states.front();
}

// A run folder of another profile, with the metadata of the case file its
// summary.json names (as the runner fills it); nothing if it cannot be read.
std::optional<CaseRun> read_folder(const fs::path& dir) {
  if (!fs::is_directory(dir) || !fs::exists(dir / "sweep.csv")) return std::nullopt;
  try {
    const fs::path summary = summary_of(dir);
    if (summary.empty()) return std::nullopt;
    const auto j = nlohmann::json::parse(read_file(summary.string()));
    CaseRun r;
    r.name = dir.filename().string();
    r.material = j.value("material", std::string());
    const std::string case_file = j.value("case_file", std::string());
    if (!case_file.empty() && fs::exists(case_file)) {
      // Planned down to the lowest_state that profile ran it to (in its key).
      const fs::path key = fs::exists(dir / "input.key") ? dir / "input.key" : dir / kPartialKeyFile;
      const double lowest = fs::exists(key) ? key_lowest_state(read_file(key.string())) : 0.0;
      set_metadata(r, load_scene(case_file), lowest), r.case_file = case_file;
    }
    else parse_case_name(r);  // the case file is gone: case_set falls back on the name
    r.name = dir.filename().string();
    r.folder = dir.string();
    read_results(r);
    if (r.scene.empty() && !r.states.empty()) r.scene = r.states.front().cells >= 2 ? "tissue" : "single_cell";
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // an unfinished or foreign folder: nothing to show
  }
}

// Whether a folder's key is today's key of its inputs (without the
// lowest_state the profile adds).
bool inputs_current(const CaseRun& c, const std::string& program) {
  const fs::path dir(c.folder);
  const fs::path key_file = fs::exists(dir / "input.key") ? dir / "input.key" : dir / kPartialKeyFile;
  if (c.case_file.empty() || !fs::exists(key_file) || !fs::exists(c.case_file)) return false;
  try {
    // A partial key is a run under way: its sweep.csv is its own only if
    // written after the key (a run refused before it cleared the folder
    // leaves the earlier sweep beside today's key).
    if (key_file.filename() == kPartialKeyFile &&
        fs::last_write_time(dir / "sweep.csv") < fs::last_write_time(key_file))
      return false;
    return key_inputs(read_file(key_file.string())) == input_key(c.case_file, load_scene(c.case_file).material_file, program);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::vector<std::pair<CaseRun, std::string>> stability_runs(const std::vector<CaseRun>& runs, const std::string& root,
                                                            const std::string& profile, const std::string& program) {
  std::vector<std::pair<CaseRun, std::string>> out;
  for (const auto& r : runs)
    if (r.scene == "tissue") out.push_back({r, profile});
  const fs::path all = fs::path(root) / "runs" / "validation";
  if (!fs::exists(all)) return out;
  std::vector<fs::path> profiles;
  for (const auto& p : fs::directory_iterator(all))
    if (p.is_directory() && p.path().filename() != profile) profiles.push_back(p.path());
  std::sort(profiles.begin(), profiles.end());
  for (const auto& prof : profiles) {
    std::vector<CaseRun> theirs;
    std::vector<fs::path> dirs;
    for (const auto& c : fs::directory_iterator(prof)) dirs.push_back(c.path());
    std::sort(dirs.begin(), dirs.end());
    for (const auto& d : dirs)
      // A step twin is another profile's noise measure, not one more sweep of its series.
      if (auto r = read_folder(d); r && r->scene == "tissue" && !r->states.empty() && r->states.front().cells >= 2 &&
                                   !is_step_twin_case(r->case_file))
        theirs.push_back(std::move(*r));
    // Of each material's porosity series: the dense tissues and the most porous level.
    for (const char* m : {"apple", "grape"}) {
      const auto series = select(theirs, {m, "tissue", Porosity::Any, true});
      int most = 0;
      for (const CaseRun* c : series) most = std::max(most, porosity_rank(*c));
      for (const CaseRun* c : series) {
        if (porosity_rank(*c) != 0 && porosity_rank(*c) != most) continue;
        // Still running, or stopped: a checkpoint and no key (the runner writes
        // the key last). A finished run cut short by --lowest-state keeps a
        // checkpoint at its next state's start beside its key.
        const bool running = fs::exists(c->folder + "/checkpoint.bin") && !fs::exists(c->folder + "/input.key");
        const bool stale = !program.empty() && !inputs_current(*c, program);
        out.push_back({*c, prof.filename().string() + (running ? " (unfinished)" : "") + (stale ? " (stale)" : "")});
      }
    }
  }
  return out;
}

// File: one block, a row per sweep: label (case and profile), material slot,
// lowest listed, lowest reached, first failure and why, the paper's limit.
std::optional<Figure> stability_figure(const std::vector<std::pair<CaseRun, std::string>>& rs) {
  if (rs.empty()) return std::nullopt;
  Blocks b;
  b.block("label,case,material,style,resolution,source_profile,lowest_listed,lowest_reached,first_failure,failure,"
          "paper_limit");
  for (const auto& [r, src] : rs) {
    const Reach a = reach_of(r);
    b.row(r.name + " (" + src + ")", r.name, r.material, material_slot(r.material), r.resolution, src, a.lowest_listed,
          a.lowest_ok, a.first_fail, a.why, 0.3);
  }
  return Figure{"fig_stability_map", "stability.gp", "replica",
                "Stability map: lowest moisture each tissue sweep reached", b.str()};
}

}  // namespace drycell::validation
