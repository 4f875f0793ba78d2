#include "spec.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "io/toml_section.hpp"

namespace drycell::study {
namespace fs = std::filesystem;

namespace {

std::vector<double> values_or_range(Section& s, const std::string& what) {
  const bool has_values = s.present("values"), has_range = s.present("range");
  if (has_values == has_range) s.fail("values", what + ": give either values = [...] or range = [low, high, count]");
  if (has_values) {
    auto v = s.numbers("values");
    if (v.empty()) s.fail("values", "must not be empty");
    return v;
  }
  const auto r = s.numbers("range");
  if (r.size() != 3 || !(r[2] >= 2) || r[2] != static_cast<long>(r[2]) || !(r[1] > r[0]))
    s.fail("range", "must be [low, high, count] with high > low and an integer count >= 2");
  std::vector<double> v;
  const int n = static_cast<int>(r[2]);
  for (int k = 0; k < n; ++k) v.push_back(r[0] + (r[1] - r[0]) * k / (n - 1));
  return v;
}

}  // namespace

StudySpec load_study_file(const std::string& path) {
  const toml::table t = parse_toml_file(path, "study");
  StudySpec s;
  s.file = path;
  Section top(&t, path, "");
  {
    Section st = top.sub("study", true);
    s.name = st.folder_word("name");
    s.description = st.text("description", std::string());
    s.base_cases = st.texts("base");
    if (s.base_cases.empty()) st.fail("base", "list at least one base case file");
    s.states = st.numbers("states", std::vector<double>{});
    if (!s.states.empty())
      if (const std::string why = drying_states_problem(s.states); !why.empty()) st.fail("states", why);
    s.seed = static_cast<uint64_t>(st.integer("seed", std::nullopt, 0));
    s.seconds_per_particle_state = st.positive("seconds_per_particle_state", 0.025);
    st.finish();
  }
  {
    Section p = top.sub("porosity", false);
    const int layouts = static_cast<int>(p.integer("layouts", 1));
    if (p.present("levels")) {
      const toml::array* arr = t["porosity"]["levels"].as_array();
      if (!arr) p.fail("levels", "must be an array of { name = ..., removed = N } tables");
      std::set<std::string> names;
      for (size_t k = 0; k < arr->size(); ++k) {
        Section l((*arr)[k].as_table(), path, "porosity.levels[" + std::to_string(k) + "]");
        if (!(*arr)[k].is_table()) p.fail("levels", "each level is a { name = ..., removed = N } table");
        Level lv;
        lv.name = l.folder_word("name");  // part of run names, which name folders
        if (lv.name.find('_') != std::string::npos)
          l.fail("name", "must be a word without '_' (it is part of run names, split at '_')");
        if (!names.insert(lv.name).second) l.fail("name", "listed twice");
        lv.removed = static_cast<int>(l.integer("removed", std::nullopt, 0));
        lv.layouts = lv.removed == 0 ? 1 : static_cast<int>(l.integer("layouts", layouts));
        l.finish();
        s.levels.push_back(lv);
      }
      std::stable_sort(s.levels.begin(), s.levels.end(),
                       [](const Level& a, const Level& b) { return a.removed < b.removed; });
      for (size_t k = 1; k < s.levels.size(); ++k)
        if (s.levels[k].removed == s.levels[k - 1].removed)
          p.fail("levels", "two levels remove the same number of cells");
    }
    if (const toml::table* pt = t["porosity"].as_table())  // levels is read above, past Section
      for (const auto& [k, _] : *pt)
        if (k.str() != "levels" && k.str() != "layouts") p.fail(std::string(k.str()), "unknown key");
  }
  {
    Section r = top.sub("resolution", false);
    for (long v : r.integers("values", std::vector<long>{})) {
      if (v < 2) r.fail("values", "wall particles per side must be at least 2");
      s.resolutions.push_back(static_cast<int>(v));
    }
    r.finish();
  }
  if (const toml::node* n = t.get("parameter")) {
    const toml::array* arr = n->as_array();
    if (!arr) throw CaseError{path, "parameter", "must be [[parameter]] tables"};
    for (size_t k = 0; k < arr->size(); ++k) {
      Section a((*arr)[k].as_table(), path, "parameter[" + std::to_string(k) + "]");
      ParameterAxis ax;
      ax.name = a.text("name");
      if (a.present("factors")) {
        ax.factors = a.numbers("factors");
        if (ax.factors.empty() || a.present("values") || a.present("range"))
          a.fail("factors", "give one of values, range or factors, not empty");
        for (double f : ax.factors)
          if (!(f > 0)) a.fail("factors", "each must be positive");
      } else {
        ax.values = values_or_range(a, ax.name);
      }
      a.finish();
      s.parameters.push_back(ax);
    }
  }
  {
    Section se = top.sub("sensitivity", false);
    if (se.present("levels")) s.sensitivity_levels = se.texts("levels");
    s.sensitivity_layouts = static_cast<int>(se.integer("layouts", 1));
    for (const auto& n : s.sensitivity_levels)
      if (std::none_of(s.levels.begin(), s.levels.end(), [&](const Level& l) { return l.name == n; }))
        se.fail("levels", "'" + n + "' is not a porosity level");
    se.finish();
  }
  {
    Section sl = top.sub("slurm", false);
    s.slurm.partition = sl.text("partition", std::string());
    s.slurm.account = sl.text("account", std::string());
    if (sl.present("extra")) s.slurm.extra = sl.texts("extra");
    s.slurm.time_factor = sl.positive("time_factor", 3.0);
    s.slurm.min_time_min = static_cast<int>(sl.integer("min_time_min", 10));
    s.slurm.max_cpus = static_cast<int>(sl.integer("max_cpus", 2));
    sl.finish();
  }
  reject_unknown_keys(t, path, {"study", "porosity", "resolution", "parameter", "sensitivity", "slurm"});
  return s;
}

}  // namespace drycell::study
