#include "accuracy_study.hpp"
#include "accuracy_figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/run_folder.hpp"
#include "io/scene.hpp"
#include "io/toml_section.hpp"
#include "validation/runner.hpp"

namespace drycell::accuracy {
namespace fs = std::filesystem;

namespace {


std::string num(double v) {
  std::ostringstream o;
  o << std::setprecision(6) << v;
  return o.str();
}

std::string tag(double f) {  // 0.5 -> "0p5" for file names
  std::string s = num(f);
  std::replace(s.begin(), s.end(), '.', 'p');
  return s;
}

// One key = value line replaced (or added after `after` if absent).
std::string set_key(std::string text, const std::string& key, const std::string& value, const std::string& after) {
  const std::regex line("(^|\\n)" + key + "\\s*=[^\\n]*");
  if (std::regex_search(text, line)) return std::regex_replace(text, line, "$1" + key + " = " + value);
  const auto at = text.find(after);
  if (at == std::string::npos) throw std::runtime_error("study: no '" + after + "' to add " + key + " after");
  return text.insert(at + after.size(), key + " = " + value + "\n");
}

}  // namespace

StudySpec load_study(const std::string& path) {
  const toml::table t = parse_toml_file(path, "study");
  StudySpec s;
  s.file = path;
  Section root(&t, path, "");
  Section st = root.sub("study", true);
  s.name = st.folder_word("name");
  s.description = st.text("description", std::string());
  st.finish();
  const toml::array* arr = t["scene"].as_array();
  if (!arr || arr->empty()) throw CaseError{path, "scene", "at least one [[scene]] is needed"};
  for (size_t k = 0; k < arr->size(); ++k) {
    const toml::table* tab = (*arr)[k].as_table();
    Section sc(tab, path, "scene[" + std::to_string(k) + "]");
    SceneSpec e;
    e.key = sc.folder_word("key");
    e.case_file = sc.text("case");
    for (long r : sc.integers("resolutions")) e.resolutions.push_back(static_cast<int>(r));
    if (e.resolutions.size() < 3) sc.fail("resolutions", "a convergence order needs at least 3 resolutions");
    std::sort(e.resolutions.begin(), e.resolutions.end());
    e.base_resolution = static_cast<int>(sc.integer("base_resolution"));
    if (std::find(e.resolutions.begin(), e.resolutions.end(), e.base_resolution) == e.resolutions.end())
      sc.fail("base_resolution", "must be one of the resolutions");
    e.dt_factor = sc.positive("dt_factor", 0.8);
    e.dt_factors = sc.numbers("dt_factors", std::vector<double>{});
    e.K_factors = sc.numbers("K_factors", std::vector<double>{});
    for (double f : e.dt_factors)
      if (!(f > 0 && f <= 1)) sc.fail("dt_factors", "each must be in (0, 1]: a fraction of the stability limit");
    for (double f : e.K_factors)
      if (!(f > 0)) sc.fail("K_factors", "each must be positive");
    if (sc.present("settles")) e.settles = sc.texts("settles");
    for (const auto& m : e.settles)
      if (m != "fast") sc.fail("settles", "unknown settle mode '" + m + "' (the ladder runs in \"dynamics\"; extra: fast)");
    sc.finish();
    s.scenes.push_back(e);
  }
  reject_unknown_keys(t, path, {"study", "scene"});
  return s;
}

std::vector<Variant> write_variant_cases(const StudySpec& spec, const StudyOptions& opt) {
  std::vector<Variant> vs;
  const fs::path cases_dir = fs::path(opt.runs_dir) / "cases";
  fs::create_directories(cases_dir);
  for (const SceneSpec& e : spec.scenes) {
    const std::string base_path = opt.root + "/" + e.case_file;
    const Scene base = load_scene(base_path);  // bad input stops here, with its message
    const std::string base_text = read_file(base_path);
    const std::string mat_text = read_file(base.material_file);
    auto add = [&](const std::string& ladder, int res, double f, double kf, const std::string& settle = "dynamics") {
      Variant v;
      v.scene = e.key, v.ladder = ladder, v.resolution = res, v.dt_factor = f, v.K_factor = kf, v.settle = settle;
      v.K_Pa = base.material.K * kf;
      v.reference = ladder == "resolution" && res == e.resolutions.back();
      const std::string name = e.key + "_k" + std::to_string(res) + "_f" + tag(f) + "_K" + tag(kf) +
                               (settle == "dynamics" ? "" : "_" + settle);
      std::string mat_path = fs::absolute(base.material_file).string();
      if (kf != 1.0) {
        // The material with K scaled: everything else as in the library.
        const std::regex K("(\\nK\\s*=\\s*\\{\\s*value\\s*=\\s*)([-+0-9.eE]+)");
        std::smatch m;
        if (!std::regex_search(mat_text, m, K)) throw CaseError{base.material_file, "K", "no K = { value = ... } line"};
        std::string txt = mat_text;
        txt.replace(m.position(2), m.length(2), num(std::stod(m.str(2)) * kf));
        // Absolute, as the unscaled one: a case's material path is read from
        // the case file's own folder, so a relative one (a relative --root)
        // would be taken twice.
        mat_path = fs::absolute(cases_dir / (base.material.name + "_K" + tag(kf) + ".toml")).string();
        atomic_write(mat_path, txt);
      }
      std::string txt = base_text;
      txt = set_key(txt, "name", "\"" + name + "\"", "[case]\n");
      txt = set_key(txt, "material", "\"" + mat_path + "\"", "[case]\n");
      txt = set_key(txt, "wall_particles_per_side", std::to_string(res), "[geometry]\n");
      txt = set_key(txt, "dt", "\"auto\"", "[run]\n");
      txt = set_key(txt, "dt_factor", num(f), "[run]\n");
      txt = set_key(txt, "max_steps", "5000000", "[run]\n");
      txt = set_key(txt, "settle", "\"" + settle + "\"", "[run]\n");
      const std::string path = (cases_dir / (name + ".toml")).string();
      if (!fs::exists(path) || read_file(path) != txt) atomic_write(path, txt);  // unchanged: keep its key valid
      v.run.case_file = fs::relative(path, opt.root).string();
      vs.push_back(v);
    };
    for (int r : e.resolutions) add("resolution", r, e.dt_factor, 1.0);
    for (double f : e.dt_factors)
      if (f != e.dt_factor) add("dt", e.base_resolution, f, 1.0);
    for (double kf : e.K_factors)
      if (kf != 1.0) add("K", e.base_resolution, e.dt_factor, kf);
    for (const auto& m : e.settles)
      for (int r : e.resolutions) add("settle_" + m, r, e.dt_factor, 1.0, m);
  }
  return vs;
}

std::vector<Variant> run_study(const StudySpec& spec, const StudyOptions& opt) {
  std::vector<Variant> vs = write_variant_cases(spec, opt);
  std::vector<validation::CaseRun> runs;
  for (const auto& v : vs) runs.push_back(v.run);
  validation::RunnerOptions ro;
  ro.drycell = opt.drycell, ro.root = opt.root, ro.runs_dir = opt.runs_dir, ro.jobs = opt.jobs;
  validation::run_cases(runs, ro);
  for (size_t k = 0; k < vs.size(); ++k) {
    vs[k].run = runs[k];
    validation::read_results(vs[k].run);
    if (const auto* last = vs[k].run.last()) {
      const std::string sj = vs[k].run.folder + "/" + state_folder_name(last->x_nominal) + "/summary.json";
      std::smatch m;
      const std::string txt = fs::exists(sj) ? read_file(sj) : "";
      if (std::regex_search(txt, m, std::regex("\"dt_min_s\":\\s*([-+0-9.eE]+)"))) vs[k].dt_s = std::stod(m.str(1));
    }
  }
  return vs;
}

namespace {

struct Metric {
  const char* name;
  double (*get)(const validation::StateRow&);
  bool relative;  // error relative to the reference value (pressure), else difference of normalised values
};

const std::vector<Metric>& metrics() {
  static const std::vector<Metric> m = {
      {"A", [](const validation::StateRow& r) { return r.A; }, false},
      {"D", [](const validation::StateRow& r) { return r.D; }, false},
      {"P", [](const validation::StateRow& r) { return r.P; }, false},
      {"R", [](const validation::StateRow& r) { return r.R; }, false},
      {"EL", [](const validation::StateRow& r) { return r.EL; }, false},
      {"C", [](const validation::StateRow& r) { return r.C; }, false},
      {"porosity", [](const validation::StateRow& r) { return r.porosity_norm; }, false},
      {"pressure", [](const validation::StateRow& r) { return r.pressure; }, true},
      // Not normalised: the mean cell area itself (um^2), where the
      // resolution error does not cancel against the run's own fresh state.
      {"area_um2", [](const validation::StateRow& r) { return r.mean_A_um2; }, true},
  };
  return m;
}

bool usable(const validation::StateRow& r) { return r.equilibrium && r.stop_reason != "unstable"; }

// Error of metric m of run v at state x against the reference; NaN if either is missing.
double error(const Variant& v, const Variant& ref, const Metric& m, double x) {
  const auto* a = v.run.at(x);
  const auto* b = ref.run.at(x);
  if (!a || !b || !usable(*a) || !usable(*b)) return NAN;
  const double va = m.get(*a), vb = m.get(*b);
  if (!std::isfinite(va) || !std::isfinite(vb)) return NAN;
  return m.relative ? (va - vb) / vb : va - vb;
}

}  // namespace

std::vector<validation::Figure> write_study_tables(const StudySpec& spec, const std::vector<Variant>& vs,
                                                   const std::string& out_dir) {
  fs::create_directories(out_dir);
  std::vector<CostPoint> points;  // the figures' rows
  std::ostringstream cost, errs, orders, table, md;
  cost << std::setprecision(6);
  errs << std::setprecision(6);
  orders << std::setprecision(4);
  cost << "case,ladder,resolution,dt_factor,dt_s,K_Pa,wall_time_s,steps,particles,stable,equilibrium,x_over_x0";
  for (const auto& m : metrics()) cost << ",error_" << m.name;
  cost << ",reference,pareto,settle\n";
  errs << "case,ladder,resolution,dt_factor,K_Pa,x_over_x0,metric,value,reference_value,error\n";
  orders << "case,metric,x_over_x0,order,points,resolutions\n";
  table << "case,metric,x_over_x0,target_error,resolution,dt_factor,K_Pa,wall_time_s,met\n";
  md << "## Accuracy against cost (" << spec.name << ")\n\n"
     << "Reference: for each scene the finest resolution of its ladder at the ladder's dt fraction and the "
        "material K. Errors are differences of the normalised metric (A/A0 ...) from the reference, and "
        "relative differences for the equilibrium pressure, at the driest state.\n\n";
  for (const SceneSpec& e : spec.scenes) {
    std::vector<const Variant*> mine;
    const Variant* ref = nullptr;
    for (const auto& v : vs)
      if (v.scene == e.key) mine.push_back(&v), ref = v.reference ? &v : ref;
    if (!ref || !ref->run.last()) continue;
    // The driest state the reference reached at equilibrium: errors against a
    // state that went unstable or stopped short would all be NaN or noise.
    double xd = NAN;
    for (const auto& s : ref->run.states)
      if (usable(s) && !(s.x_nominal >= xd)) xd = s.x_nominal;
    const auto* rl = ref->run.last();
    if (!std::isfinite(xd))  // the rows are still written (their costs, NaN errors); no orders or targets
      md << "**" << e.key << "**: the reference (" << ref->run.name << ") reached no state at equilibrium ("
         << rl->stop_reason << " at X/X0 " << rl->x_nominal << "): no errors measured.\n\n";
    else if (xd != rl->x_nominal)
      md << "**" << e.key << "**: the reference's driest state X/X0 " << rl->x_nominal << " ended by "
         << rl->stop_reason << "; errors are measured at X/X0 " << xd << ", the driest it reached at equilibrium.\n\n";
    // Per run: errors at the driest state; Pareto over (wall time, |error A|).
    std::vector<double> eA(mine.size()), wt(mine.size());
    for (size_t k = 0; k < mine.size(); ++k) eA[k] = std::abs(error(*mine[k], *ref, metrics()[0], xd)), wt[k] = mine[k]->run.wall_time();
    for (size_t k = 0; k < mine.size(); ++k) {
      const Variant& v = *mine[k];
      const auto* last = v.run.last();
      bool pareto = !v.reference && std::isfinite(eA[k]);
      for (size_t q = 0; q < mine.size() && pareto; ++q)
        if (q != k && !mine[q]->reference && std::isfinite(eA[q]) && wt[q] <= wt[k] && eA[q] <= eA[k] &&
            (wt[q] < wt[k] || eA[q] < eA[k]))
          pareto = false;
      const bool stable = last && last->stop_reason != "unstable";
      bool all_eq = !v.run.states.empty();
      for (const auto& s : v.run.states) all_eq = all_eq && s.equilibrium;
      cost << e.key << "," << v.ladder << "," << v.resolution << "," << v.dt_factor << "," << v.dt_s << "," << v.K_Pa
           << "," << v.run.wall_time() << "," << v.run.steps() << "," << (last ? last->particles : 0) << ","
           << (stable ? 1 : 0) << "," << (all_eq ? 1 : 0) << "," << xd;
      for (const auto& m : metrics()) cost << "," << error(v, *ref, m, xd);
      cost << "," << (v.reference ? 1 : 0) << "," << (pareto ? 1 : 0) << "," << v.settle << "\n";
      auto err = [&](const std::string& name) {
        for (const auto& m : metrics())
          if (m.name == name) return error(v, *ref, m, xd);
        return double(NAN);
      };
      points.push_back({e.key, v.ladder, v.resolution, v.dt_s, v.K_Pa, v.run.wall_time(), err("A"), err("P"),
                        err("area_um2"), err("pressure"), v.reference, pareto, v.settle});
      for (const auto& s : ref->run.states)
        for (const auto& m : metrics()) {
          const auto* a = v.run.at(s.x_nominal);
          errs << e.key << "," << v.ladder << "," << v.resolution << "," << v.dt_factor << "," << v.K_Pa << ","
               << s.x_nominal << "," << m.name << "," << (a ? m.get(*a) : NAN) << "," << m.get(s) << ","
               << error(v, *ref, m, s.x_nominal) << "\n";
        }
    }
    if (!std::isfinite(xd)) continue;  // nothing to fit or to meet
    // Observed order: least squares of ln|e| on ln k over the resolution
    // ladder without the reference (whose error is zero by construction).
    md << "### " << e.key << " (`" << e.case_file << "`, reference " << ref->resolution << " a side)\n\n"
       << "| metric | observed order at X/X0 = " << xd << " | points |\n|---|---|---|\n";
    for (const auto& m : metrics()) {
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      int n = 0;
      std::string used;
      for (const Variant* v : mine) {
        if (v->ladder != "resolution" || v->reference) continue;
        const double err = std::abs(error(*v, *ref, m, xd));
        if (!(err > 0) || !std::isfinite(err)) continue;
        const double x = std::log(double(v->resolution)), y = std::log(err);
        sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
        if (!used.empty()) used += ' ';
        used += std::to_string(v->resolution);
      }
      const double order = n >= 2 ? -(n * sxy - sx * sy) / (n * sxx - sx * sx) : NAN;
      orders << e.key << "," << m.name << "," << xd << "," << order << "," << n << "," << used << "\n";
      if (n >= 2) md << "| " << m.name << " | " << num(order) << " | " << used << " |\n";
    }
    md << "\n| target error in A/A0 at X/X0 = " << xd << " | cheapest run that meets it | wall time (s) |\n|---|---|---|\n";
    for (double target : {0.01, 0.02, 0.05}) {
      const Variant* best = nullptr;
      for (size_t k = 0; k < mine.size(); ++k)
        if (!mine[k]->reference && eA[k] <= target && (!best || wt[k] < best->run.wall_time())) best = mine[k];
      table << e.key << ",A," << xd << "," << target << ",";
      if (best)
        table << best->resolution << "," << best->dt_factor << "," << best->K_Pa << "," << best->run.wall_time() << ",1\n";
      else
        table << ",,,,0\n";
      md << "| " << target * 100 << " % | "
         << (best ? "resolution " + std::to_string(best->resolution) + ", dt " + num(best->dt_factor) +
                        " of the limit, K = " + num(best->K_Pa) + " Pa"
                  : std::string("none below the reference"))
         << " | " << (best ? num(best->run.wall_time()) : "-") << " |\n";
    }
    md << "\nReference run: " << ref->run.wall_time() << " s wall, " << ref->run.steps() << " steps, "
       << (ref->run.last() ? ref->run.last()->particles : 0) << " particles.\n\n";
  }
  atomic_write(out_dir + "/accuracy_cost.csv", cost.str());
  atomic_write(out_dir + "/accuracy_errors.csv", errs.str());
  atomic_write(out_dir + "/accuracy_orders.csv", orders.str());
  atomic_write(out_dir + "/accuracy_table.csv", table.str());
  atomic_write(out_dir + "/accuracy_summary.md", md.str());
  // Both figure files always (reports/accuracy_figures.sh draws both); the
  // validation report lists only the ones with a point to draw.
  std::vector<bool> drawable;
  std::vector<validation::Figure> figs = accuracy_figures(points, drawable), out;
  for (size_t k = 0; k < figs.size(); ++k) {
    atomic_write(out_dir + "/" + figs[k].name + ".dat", figs[k].data);
    if (drawable[k]) out.push_back(figs[k]);
  }
  return out;
}

}  // namespace drycell::accuracy
