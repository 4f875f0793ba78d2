#include "plan.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/scene.hpp"
#include "layouts.hpp"
#include "model/state.hpp"
#include "text_edit.hpp"

namespace drycell::study {
namespace fs = std::filesystem;

namespace {

std::string list_text(const std::vector<int>& v) {
  std::string s = "[";
  for (size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + std::to_string(v[k]);
  return s + "]";
}

std::string list_text(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + toml_number(v[k]);
  return s + "]";
}

std::string two_digits(int k) {
  std::ostringstream o;
  o << std::setw(2) << std::setfill('0') << k;
  return o.str();
}

void write_if_changed(const std::string& path, const std::string& text) {
  if (!fs::exists(path) || read_file(path) != text) atomic_write(path, text);
}

// Parameters that are keys of the case file rather than of the material
// (issue 13 point 6 asks for the fluid-wall gap): their section and the base
// case's value. Every other parameter name is a material key.
struct CaseAxis {
  const char* name;
  const char* section;
  double (*base_value)(const Scene&);
};
constexpr CaseAxis kCaseAxes[] = {
    {"fluid_wall_gap", "geometry", [](const Scene& s) { return s.layout.fluid_gap; }},
};
const CaseAxis* case_axis(const std::string& name) {
  for (const CaseAxis& a : kCaseAxes)
    if (name == a.name) return &a;
  return nullptr;
}

}  // namespace

Plan make_plan(const StudySpec& spec, const std::string& root, const std::string& study_dir) {
  Plan plan;
  plan.spec = spec;
  plan.dir = fs::absolute(study_dir).lexically_normal().string();
  const fs::path cases_dir = fs::path(plan.dir) / "cases", mats_dir = cases_dir / "materials";
  fs::create_directories(mats_dir);
  for (const std::string& base_rel : spec.base_cases) {
    const std::string base_path = root + "/" + base_rel;
    const Scene base = load_scene(base_path);  // bad input stops here, with its message
    const std::string mat = base.material.name;
    if (std::find(plan.materials.begin(), plan.materials.end(), mat) != plan.materials.end())
      throw CaseError{spec.file, "study.base", "two base cases of material " + mat};
    if (!spec.levels.empty() && base.scene_kind != "tissue")
      throw CaseError{spec.file, "porosity.levels", base_rel + " is not a tissue"};
    plan.materials.push_back(mat);
    const std::string base_text = read_file(base_path), mat_text = read_file(base.material_file);
    std::vector<int> resolutions = spec.resolutions.empty() ? std::vector<int>{base.layout.per_side} : spec.resolutions;
    const int base_res = std::find(resolutions.begin(), resolutions.end(), base.layout.per_side) != resolutions.end()
                             ? base.layout.per_side
                             : resolutions.front();
    plan.base_resolution.push_back(base_res);

    // The levels and their layouts (the same for every material: paired comparisons).
    struct LevelLayouts {
      Level level;
      std::vector<std::vector<int>> cells;
      std::vector<uint64_t> seeds;
    };
    std::vector<LevelLayouts> levels;
    if (spec.levels.empty()) {
      levels.push_back({Level{"base", static_cast<int>(base.layout.removed.size()), 1}, {base.layout.removed}, {0}});
    } else {
      const Honeycomb h = honeycomb_of(base.layout, 0.5 * base.material.D0, base.material.Tp);
      for (const Level& lv : spec.levels) {
        LevelLayouts ll{lv, {}, {}};
        for (int k = 0; k < lv.layouts; ++k) {
          const uint64_t seed = lv.removed == 0 ? 0 : layout_seed(spec.seed, lv.name, k);
          try {
            ll.cells.push_back(lv.removed == 0 ? std::vector<int>{} : draw_layout(h, lv.removed, seed, ll.cells));
          } catch (const std::runtime_error& e) {
            throw CaseError{spec.file, "porosity.levels", lv.name + ": " + e.what()};
          }
          ll.seeds.push_back(seed);
        }
        levels.push_back(ll);
      }
    }

    auto material_copy = [&](const std::string& param, double value) {
      std::string name = mat, text = mat_text;
      if (!param.empty() && !case_axis(param)) {
        name += "_" + param + "-" + file_tag(value);
        try {
          text = set_material_value(mat_text, param, value);
        } catch (const std::runtime_error& e) {
          throw CaseError{spec.file, "parameter", e.what()};
        }
      }
      const fs::path p = mats_dir / (name + ".toml");
      write_if_changed(p.string(), text);
      return p.string();
    };

    auto add = [&](const LevelLayouts& ll, int k, int res, const std::string& param, double value, double base_value) {
      PlannedRun r;
      r.material = mat, r.level = ll.level.name, r.removed = ll.level.removed, r.layout = k;
      r.seed = ll.seeds[k], r.cells = ll.cells[k], r.resolution = res;
      r.parameter = param, r.value = value, r.base_value = base_value, r.ensemble = param.empty();
      r.name = mat + "_" + ll.level.name + "_L" + two_digits(k) + (param.empty() ? "" : "_" + param + "-" + file_tag(value)) +
               "_k" + std::to_string(res);
      r.material_file = material_copy(param, value);
      std::string txt = base_text;
      try {
        txt = set_key(txt, "case", "name", "\"" + r.name + "\"");
        txt = set_key(txt, "case", "material", "\"materials/" + fs::path(r.material_file).filename().string() + "\"");
        txt = set_key(txt, "geometry", "wall_particles_per_side", std::to_string(res));
        if (!spec.levels.empty()) txt = set_key(txt, "geometry", "removed_cells", list_text(r.cells));
        if (!spec.states.empty()) txt = set_key(txt, "drying", "states", list_text(spec.states));
        if (const CaseAxis* ca = case_axis(param)) txt = set_key(txt, ca->section, ca->name, toml_number(value));
      } catch (const std::runtime_error& e) {
        throw CaseError{base_path, "study", e.what()};
      }
      txt = "# Generated by drycell-study from " + base_rel + " (study " + spec.name + "; layout seed " +
            std::to_string(r.seed) + ").\n" + txt;
      r.case_file = (cases_dir / (r.name + ".toml")).string();
      // A value listed twice (or two that print alike) names one run twice:
      // both would share one run folder. Say which key of the study, before
      // any engine runs.
      for (const auto& o : plan.runs)
        if (o.name == r.name)
          throw CaseError{spec.file, param.empty() ? "resolution.values" : "parameter " + param,
                          "gives the run " + r.name + " twice (a value listed twice?)"};
      write_if_changed(r.case_file, txt);
      const Scene sc = load_scene(r.case_file);  // the loader's rules: interior pores, none touching, ...
      const State st = build_state(sc.material, sc.layout);
      r.particles = st.n_fluid() + st.n_wall();
      r.states = static_cast<int>(sc.states.size());
      r.estimate_s = spec.seconds_per_particle_state * static_cast<double>(r.particles) * r.states;
      plan.runs.push_back(r);
    };

    for (int res : resolutions)
      for (const auto& ll : levels)
        for (int k = 0; k < ll.level.layouts; ++k) add(ll, k, res, "", 0, 0);
    for (const ParameterAxis& ax : spec.parameters) {
      double base_value = 0;
      try {
        const CaseAxis* ca = case_axis(ax.name);
        base_value = ca ? ca->base_value(base) : material_value(mat_text, ax.name);
      } catch (const std::runtime_error& e) {
        throw CaseError{spec.file, "parameter", e.what()};
      }
      std::vector<double> vals = ax.values;
      for (double f : ax.factors) vals.push_back(f * base_value);
      for (double v : vals) {
        if (v == base_value) continue;  // the ensemble run already is this one
        for (const auto& ll : levels) {
          if (!spec.sensitivity_levels.empty() && std::find(spec.sensitivity_levels.begin(), spec.sensitivity_levels.end(),
                                                            ll.level.name) == spec.sensitivity_levels.end())
            continue;
          for (int k = 0; k < std::min(spec.sensitivity_layouts, ll.level.layouts); ++k)
            add(ll, k, base_res, ax.name, v, base_value);
        }
      }
    }
  }
  return plan;
}

void write_plan_files(const Plan& plan) {
  std::ostringstream csv;
  csv << std::setprecision(10);
  csv << "run,material,level,removed,layout,seed,removed_cells,resolution,parameter,value,base_value,ensemble,"
         "particles,states,estimate_s,case_file\n";
  nlohmann::json j;
  j["study"] = plan.spec.name;
  j["description"] = plan.spec.description;
  j["study_file"] = plan.spec.file;
  j["seed"] = plan.spec.seed;
  j["folder"] = plan.dir;
  double total = 0;
  for (const auto& r : plan.runs) {
    std::string cells;
    for (size_t k = 0; k < r.cells.size(); ++k) {
      if (k) cells += ' ';
      cells += std::to_string(r.cells[k]);
    }
    csv << r.name << "," << r.material << "," << r.level << "," << r.removed << "," << r.layout << "," << r.seed << ","
        << cells << "," << r.resolution << "," << r.parameter << "," << (r.parameter.empty() ? "" : toml_number(r.value))
        << "," << (r.parameter.empty() ? "" : toml_number(r.base_value)) << "," << (r.ensemble ? 1 : 0) << ","
        << r.particles << "," << r.states << "," << std::llround(r.estimate_s) << ","
        << fs::relative(r.case_file, plan.dir).string() << "\n";
    nlohmann::json e = {{"run", r.name},         {"material", r.material},   {"level", r.level},
                        {"removed", r.removed},  {"layout", r.layout},       {"seed", r.seed},
                        {"removed_cells", r.cells}, {"resolution", r.resolution}, {"ensemble", r.ensemble},
                        {"particles", r.particles}, {"states", r.states},   {"estimate_s", r.estimate_s},
                        {"case_file", fs::relative(r.case_file, plan.dir).string()}};
    if (!r.parameter.empty()) e["parameter"] = {{"name", r.parameter}, {"value", r.value}, {"base_value", r.base_value}};
    j["runs"].push_back(e);
    total += r.estimate_s;
  }
  j["estimate_core_s"] = total;
  atomic_write(plan.dir + "/plan.csv", csv.str());
  atomic_write(plan.dir + "/plan.json", j.dump(1) + "\n");
}

std::vector<validation::CaseRun> case_runs(const Plan& plan, const std::string& root) {
  std::vector<validation::CaseRun> out;
  for (const auto& r : plan.runs) {
    validation::CaseRun c;
    c.case_file = fs::relative(r.case_file, fs::absolute(root)).string();
    out.push_back(c);
  }
  return out;
}

}  // namespace drycell::study
