#include "profile.hpp"

#include <algorithm>
#include <filesystem>

#include "checks.hpp"
#include "io/toml_section.hpp"

namespace drycell::validation {
namespace fs = std::filesystem;

Profile load_profile(const std::string& path, const std::string& root, const std::string& fallback_name) {
  const toml::table t = parse_toml_file(path, "profile");
  reject_unknown_keys(t, path, {"profile", "cases", "checks", "accuracy", "noise"});
  Profile p;
  p.file = path;
  Section top(&t, path, "");

  Section head = top.sub("profile", false);
  p.name = head.present("name") ? head.folder_word("name") : fallback_name;
  p.description = head.text("description", std::string());
  head.finish();

  Section cases = top.sub("cases", true);
  p.cases = cases.texts("list");
  if (p.cases.empty()) cases.fail("list", "missing or empty");
  std::set<std::string> seen;
  for (const auto& c : p.cases) {
    // Two runs of one case would share its run folder.
    if (!seen.insert(fs::path(c).lexically_normal().string()).second) cases.fail("list", "case " + c + " listed twice");
    if (!fs::exists(root + "/" + c)) cases.fail("list", "case " + c + " not found under " + root);
  }
  if (cases.present("lowest_state")) {
    p.lowest_state = cases.number("lowest_state");
    if (!(p.lowest_state > 0 && p.lowest_state <= 1)) cases.fail("lowest_state", "must be a number in (0, 1]");
  }
  cases.finish();

  Section checks = top.sub("checks", false);
  if (checks.present("required")) {
    const auto& known = check_groups();
    for (const auto& g : checks.texts("required")) {
      if (std::find(known.begin(), known.end(), g) == known.end()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        checks.fail("required", "unknown check group '" + g + "' (one of: " + list + ")");
      }
      p.required.insert(g);
    }
  }
  p.judged_reading = checks.choice("judged_reading", {"turgor_controlled", "prescribed_moisture"},
                                   std::string("prescribed_moisture"));
  checks.finish();

  Section acc = top.sub("accuracy", false);
  if (acc.present("study")) {
    p.accuracy_study = acc.text("study");
    if (!fs::exists(root + "/" + *p.accuracy_study)) acc.fail("study", "file " + *p.accuracy_study + " not found");
  }
  acc.finish();

  Section noise = top.sub("noise", false);
  if (noise.present("step_twins")) {
    p.step_twins = noise.texts("step_twins");
    for (const auto& c : p.step_twins)
      if (!seen.count(fs::path(c).lexically_normal().string()))
        noise.fail("step_twins", "case " + c + " is not in [cases] list: a twin measures the noise of a listed case");
    if (std::set<std::string>(p.step_twins.begin(), p.step_twins.end()).size() != p.step_twins.size())
      noise.fail("step_twins", "a case is listed twice");
    if (!noise.present("dt_factor")) noise.fail("dt_factor", "missing: the step the twins run at");
    p.step_twin_dt_factor = noise.number("dt_factor");
    if (!(p.step_twin_dt_factor > 0 && p.step_twin_dt_factor <= 1))
      noise.fail("dt_factor", "must be in (0, 1]: a fraction of the stability limit");
  }
  noise.finish();
  return p;
}

}  // namespace drycell::validation
