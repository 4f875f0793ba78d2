#include "step_twins.hpp"

#include <filesystem>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/scene.hpp"
#include "validation/study/text_edit.hpp"

namespace drycell::validation {
namespace fs = std::filesystem;
namespace {
// A TOML basic string of a name or path (a path may hold a quote or a backslash).
std::string toml_string(const std::string& s) {
  std::string q(1, '"');
  for (char c : s) {
    if (c == '"' || c == '\\') q.push_back('\\');
    q.push_back(c);
  }
  q.push_back('"');
  return q;
}
}  // namespace

bool is_step_twin_case(const std::string& case_file) {
  return fs::path(case_file).parent_path().filename() == kStepTwinCases;
}

std::string step_twin_name(const std::string& case_name, double dt_factor) {
  return case_name + "_dt" + study::file_tag(dt_factor);
}

std::vector<CaseRun> write_step_twins(const Profile& p, const std::string& root, const std::string& cases_dir) {
  std::vector<CaseRun> out;
  if (p.step_twins.empty()) return out;
  fs::create_directories(cases_dir);
  const double f = p.step_twin_dt_factor;
  for (const auto& c : p.step_twins) {
    const std::string path = root + "/" + c;
    const Scene sc = load_scene(path);  // bad input stops here, with its message
    if (sc.run.dt > 0) throw CaseError{path, "run.dt", "a fixed step: its step twin (profile [noise]) needs dt = \"auto\""};
    if (sc.run.dt_factor == f)
      throw CaseError{path, "run.dt_factor", "already " + study::toml_number(f) + ", the step twins' (profile [noise])"};
    std::string txt = read_file(path);
    try {
      txt = study::set_key(txt, "case", "name", toml_string(step_twin_name(sc.name, f)));
      txt = study::set_key(txt, "case", "material", toml_string(fs::absolute(sc.material_file).string()));
      txt = study::set_key(txt, "run", "dt_factor", study::toml_number(f));
    } catch (const std::runtime_error& e) {
      throw CaseError{path, "step twin", e.what()};
    }
    const std::string twin = (fs::path(cases_dir) / (step_twin_name(sc.name, f) + ".toml")).string();
    if (!fs::exists(twin) || read_file(twin) != txt) atomic_write(twin, txt);  // unchanged: keep its run current
    CaseRun r;
    r.case_file = fs::relative(fs::absolute(twin), fs::absolute(root)).string();
    r.step_twin_of = sc.name;
    out.push_back(r);
  }
  return out;
}

void adopt_primaries(std::vector<CaseRun>& twins, const std::vector<CaseRun>& primaries) {
  for (auto& t : twins)
    for (const auto& p : primaries)
      if (p.name == t.step_twin_of && p.step_twin_of.empty()) {
        t.variant = p.variant;
        t.resolution = p.resolution;
      }
}

const CaseRun* step_twin(const std::vector<CaseRun>& twins, const CaseRun* c) {
  if (!c) return nullptr;
  for (const auto& t : twins)
    if (t.step_twin_of == c->name) return &t;
  return nullptr;
}

}  // namespace drycell::validation
