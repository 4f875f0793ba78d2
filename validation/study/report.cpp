#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "figures.hpp"
#include "io/atomic_file.hpp"
#include "stats.hpp"

namespace drycell::study {
namespace fs = std::filesystem;
using validation::CaseRun;
using validation::StateRow;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Metric {
  const char* name;
  double (*get)(const StateRow&);
};
const Metric kA{"A/A0", [](const StateRow& r) { return r.A; }};
const Metric kP{"P/P0", [](const StateRow& r) { return r.P; }};
const Metric kPorosity{"porosity/porosity0", [](const StateRow& r) { return r.porosity_norm; }};
const Metric kPoreA{"pore_A/A0", [](const StateRow& r) { return r.pore_A_norm; }};

bool usable(const StateRow& r) { return r.equilibrium && r.stop_reason != "unstable"; }

double value_at(const CaseRun& c, double x, const Metric& m) {
  const StateRow* r = c.at(x);
  return r && usable(*r) ? m.get(*r) : kNaN;
}

std::string fmt(double v) {
  if (std::isnan(v)) return "nan";
  std::ostringstream o;
  o << std::setprecision(8) << v;
  return o.str();
}

// The ensemble runs of one material and resolution, by level (sorted by cells removed).
struct Group {
  std::string level;
  int removed = 0;
  std::vector<size_t> runs;  // indices into plan.runs, in plan order
};

std::vector<Group> groups_of(const Plan& plan, const std::string& mat, int res) {
  std::map<std::pair<int, std::string>, Group> g;
  for (size_t k = 0; k < plan.runs.size(); ++k) {
    const auto& r = plan.runs[k];
    if (!r.ensemble || r.material != mat || r.resolution != res) continue;
    Group& e = g[{r.removed, r.level}];
    e.level = r.level, e.removed = r.removed;
    e.runs.push_back(k);
  }
  std::vector<Group> out;
  for (auto& [_, e] : g) out.push_back(e);
  return out;
}

std::vector<std::pair<std::string, int>> material_resolutions(const Plan& plan) {
  std::vector<std::pair<std::string, int>> out;
  for (const auto& r : plan.runs)
    if (r.ensemble && std::find(out.begin(), out.end(), std::make_pair(r.material, r.resolution)) == out.end())
      out.emplace_back(r.material, r.resolution);
  return out;
}

// The driest nominal state any of the runs reached.
double driest(const std::vector<size_t>& idx, const std::vector<CaseRun>& runs) {
  double x = kNaN;
  for (size_t k : idx)
    for (const auto& s : runs[k].states)
      if (std::isnan(x) || s.x_nominal < x) x = s.x_nominal;
  return x;
}

std::vector<double> values(const Group& g, const std::vector<CaseRun>& runs, double x, const Metric& m) {
  std::vector<double> v;
  for (size_t k : g.runs) v.push_back(value_at(runs[k], x, m));
  return v;
}

// Layout 0 of the group (the single layout the paper would have run).
double first_layout(const Group& g, const Plan& plan, const std::vector<CaseRun>& runs, double x, const Metric& m) {
  for (size_t k : g.runs)
    if (plan.runs[k].layout == 0) return value_at(runs[k], x, m);
  return kNaN;
}

Comparison compare(int claim, const std::string& mat, int res, double x, const Metric& m, const std::string& ga,
                   std::vector<double> a, const std::string& gb, std::vector<double> b, int expected) {
  Comparison c;
  c.claim = claim, c.material = mat, c.resolution = res, c.x_nominal = x, c.metric = m.name;
  c.group_a = ga, c.group_b = gb, c.a = std::move(a), c.b = std::move(b), c.expected = expected;
  const Welch w = welch_test(c.a, c.b);
  c.diff = w.diff, c.t = w.t, c.df = w.df, c.p = w.valid ? w.p : kNaN, c.cohen_d = w.cohen_d;
  c.verdict = verdict(w, expected);
  return c;
}

}  // namespace

std::string combine(const std::vector<Comparison>& parts) {
  if (parts.empty()) return "INCONCLUSIVE";
  bool all_pass = true;
  for (const auto& p : parts) {
    if (p.verdict == "FAIL") return "FAIL";
    all_pass = all_pass && p.verdict == "PASS";
  }
  return all_pass ? "PASS" : "INCONCLUSIVE";
}

std::vector<ClaimVerdict> judge_claims(const Plan& plan, const std::vector<CaseRun>& runs) {
  std::vector<ClaimVerdict> out;
  for (const auto& [mat, res] : material_resolutions(plan)) {
    const auto groups = groups_of(plan, mat, res);
    std::vector<size_t> all;
    for (const auto& g : groups) all.insert(all.end(), g.runs.begin(), g.runs.end());
    const double x = driest(all, runs);
    std::vector<const Group*> porous;
    for (const auto& g : groups)
      if (g.removed > 0) porous.push_back(&g);
    auto single = [](bool applicable, bool ok, bool finite) {
      return !applicable || !finite ? std::string("NOT APPLICABLE") : std::string(ok ? "PASS" : "FAIL");
    };
    auto finish = [&](ClaimVerdict& v, bool applicable) {
      v.material = mat, v.resolution = res, v.x_nominal = x;
      v.verdict = applicable ? combine(v.parts) : "NOT APPLICABLE";
      out.push_back(v);
    };
    // Claim 1: every more porous level keeps more of its cell area (A/A0) than the least porous.
    {
      ClaimVerdict v;
      v.claim = 1;
      const bool app = groups.size() >= 2 && !std::isnan(x);
      bool ok = true, finite = true;
      if (app) {
        const Group& base = groups.front();
        const double b0 = first_layout(base, plan, runs, x, kA);
        for (size_t k = 1; k < groups.size(); ++k) {
          v.parts.push_back(compare(1, mat, res, x, kA, base.level, values(base, runs, x, kA), groups[k].level,
                                    values(groups[k], runs, x, kA), +1));
          const double s = first_layout(groups[k], plan, runs, x, kA);
          finite = finite && !std::isnan(s) && !std::isnan(b0);
          ok = ok && s > b0;
        }
      }
      v.single_layout = single(app, ok, finite);
      finish(v, app);
    }
    const bool two_porous = porous.size() >= 2 && !std::isnan(x);
    const Group* lo = two_porous ? porous.front() : nullptr;
    const Group* hi = two_porous ? porous.back() : nullptr;
    // Claim 3: pores of the most porous level keep more of their area than those of the least porous.
    {
      ClaimVerdict v;
      v.claim = 3;
      bool ok = false, finite = false;
      if (two_porous) {
        v.parts.push_back(compare(3, mat, res, x, kPoreA, lo->level, values(*lo, runs, x, kPoreA), hi->level,
                                  values(*hi, runs, x, kPoreA), +1));
        const double a = first_layout(*lo, plan, runs, x, kPoreA), b = first_layout(*hi, plan, runs, x, kPoreA);
        ok = b > a, finite = !std::isnan(a) && !std::isnan(b);
      }
      v.single_layout = single(two_porous, ok, finite);
      finish(v, two_porous);
    }
    // Claim 5: porosity/porosity0 falls below 1 at every level, and lowest at the least porous.
    {
      ClaimVerdict v;
      v.claim = 5;
      bool ok = true, finite = true;
      if (two_porous) {
        for (const Group* g : porous) {
          v.parts.push_back(compare(5, mat, res, x, kPorosity, "fresh", {1.0}, g->level, values(*g, runs, x, kPorosity), -1));
          const double s = first_layout(*g, plan, runs, x, kPorosity);
          finite = finite && !std::isnan(s);
          ok = ok && s < 1.0;
        }
        v.parts.push_back(compare(5, mat, res, x, kPorosity, hi->level, values(*hi, runs, x, kPorosity), lo->level,
                                  values(*lo, runs, x, kPorosity), -1));
        ok = ok && first_layout(*lo, plan, runs, x, kPorosity) < first_layout(*hi, plan, runs, x, kPorosity);
      }
      v.single_layout = single(two_porous, ok, finite);
      finish(v, two_porous);
    }
  }
  return out;
}

double elasticity(double p0, double y0, double p_low, double y_low, double p_high, double y_high, std::string& method) {
  const bool low = !std::isnan(p_low) && !std::isnan(y_low), high = !std::isnan(p_high) && !std::isnan(y_high);
  if (std::isnan(y0) || y0 == 0 || p0 == 0) return method = "none", kNaN;
  if (low && high) return method = "central", ((y_high - y_low) / y0) / ((p_high - p_low) / p0);
  if (high) return method = "forward", ((y_high - y0) / y0) / ((p_high - p0) / p0);
  if (low) return method = "backward", ((y0 - y_low) / y0) / ((p0 - p_low) / p0);
  return method = "none", kNaN;
}

std::vector<Sensitivity> sensitivities(const Plan& plan, const std::vector<CaseRun>& runs) {
  std::vector<Sensitivity> out;
  const std::vector<Metric> outputs = {kA, kP, kPorosity};
  for (size_t mi = 0; mi < plan.materials.size(); ++mi) {
    const std::string& mat = plan.materials[mi];
    const int base_res = plan.base_resolution[mi];
    // The axes: each material parameter, and the resolution when it varies.
    struct Axis {
      std::string name;
      double base = 0;
      std::vector<double> values;
    };
    std::vector<Axis> axes;
    for (const auto& ax : plan.spec.parameters) {
      Axis a{ax.name, kNaN, {}};
      for (const auto& r : plan.runs)
        if (r.material == mat && r.parameter == ax.name) a.base = r.base_value;
      for (double v : ax.values)
        if (v != a.base) a.values.push_back(v);
      for (double f : ax.factors)
        if (f * a.base != a.base) a.values.push_back(f * a.base);
      if (!std::isnan(a.base)) axes.push_back(a);
    }
    if (plan.spec.resolutions.size() > 1) {
      Axis a{"wall_particles_per_side", static_cast<double>(base_res), {}};
      for (int r : plan.spec.resolutions)
        if (r != base_res) a.values.push_back(r);
      axes.push_back(a);
    }
    std::vector<std::string> levels = plan.spec.sensitivity_levels;
    if (levels.empty())
      for (const auto& r : plan.runs)
        if (r.material == mat && std::find(levels.begin(), levels.end(), r.level) == levels.end()) levels.push_back(r.level);
    for (const std::string& level : levels) {
      // Runs of this material and level on the sensitivity layouts, by (axis, value).
      auto pick = [&](const std::string& axis, double v) {
        std::vector<size_t> idx;
        for (size_t k = 0; k < plan.runs.size(); ++k) {
          const auto& r = plan.runs[k];
          if (r.material != mat || r.level != level || r.layout >= plan.spec.sensitivity_layouts) continue;
          const bool is_base = r.ensemble && r.resolution == base_res;
          const bool match = axis.empty() ? is_base
                             : axis == "wall_particles_per_side" ? r.ensemble && r.resolution == static_cast<int>(v)
                                                                 : r.parameter == axis && r.value == v;
          if (match) idx.push_back(k);
        }
        return idx;
      };
      const auto base_idx = pick("", 0);
      if (base_idx.empty()) continue;
      const double x = driest(base_idx, runs);
      auto mean_of = [&](const std::vector<size_t>& idx, const Metric& m) {
        std::vector<double> v;
        for (size_t k : idx) v.push_back(value_at(runs[k], x, m));
        return summarise(v).mean;
      };
      for (const Axis& ax : axes) {
        double p_low = kNaN, p_high = kNaN;
        for (double v : ax.values) {
          if (v < ax.base && (std::isnan(p_low) || v > p_low)) p_low = v;
          if (v > ax.base && (std::isnan(p_high) || v < p_high)) p_high = v;
        }
        for (const Metric& m : outputs) {
          Sensitivity s;
          s.material = mat, s.level = level, s.parameter = ax.name, s.output = m.name;
          s.base_value = ax.base, s.low_value = p_low, s.high_value = p_high;
          s.y_base = mean_of(base_idx, m);
          s.y_low = std::isnan(p_low) ? kNaN : mean_of(pick(ax.name, p_low), m);
          s.y_high = std::isnan(p_high) ? kNaN : mean_of(pick(ax.name, p_high), m);
          s.layouts = static_cast<int>(base_idx.size());
          s.elasticity = elasticity(ax.base, s.y_base, p_low, s.y_low, p_high, s.y_high, s.method);
          if (s.method != "none") out.push_back(s);
        }
      }
    }
  }
  // Tornado order: per material, level and output, the largest |elasticity| first.
  std::stable_sort(out.begin(), out.end(), [](const Sensitivity& a, const Sensitivity& b) {
    if (a.material != b.material) return a.material < b.material;
    if (a.level != b.level) return a.level < b.level;
    if (a.output != b.output) return a.output < b.output;
    const double ea = std::isnan(a.elasticity) ? -1 : std::abs(a.elasticity);
    const double eb = std::isnan(b.elasticity) ? -1 : std::abs(b.elasticity);
    return ea > eb;
  });
  return out;
}

void write_report(const Plan& plan, const std::vector<CaseRun>& runs, const std::string& out_dir) {
  fs::create_directories(out_dir);
  // Ensemble curves.
  std::vector<EnsemblePoint> points;  // the same rows for the figures
  std::ostringstream ens;
  ens << "material,resolution,level,removed,x_nominal,n,x_measured_mean,x_measured_sd";
  const std::vector<Metric> curves = {kA, kP, kPorosity, kPoreA};
  const std::vector<std::string> cols = {"A", "P", "porosity_norm", "pore_A_norm"};
  for (const auto& c : cols) ens << "," << c << "_mean," << c << "_lo," << c << "_hi," << c << "_n";
  ens << "\n";
  for (const auto& [mat, res] : material_resolutions(plan))
    for (const Group& g : groups_of(plan, mat, res)) {
      std::set<double, std::greater<>> xs;
      for (size_t k : g.runs)
        for (const auto& s : runs[k].states) xs.insert(s.x_nominal);
      for (double x : xs) {
        std::vector<double> xm;
        for (size_t k : g.runs) {
          const StateRow* r = runs[k].at(x);
          xm.push_back(r && usable(*r) ? r->x_measured : kNaN);
        }
        const Summary sx = summarise(xm);
        ens << mat << "," << res << "," << g.level << "," << g.removed << "," << fmt(x) << "," << sx.n << ","
            << fmt(sx.mean) << "," << fmt(sx.sd);
        EnsemblePoint pt{mat, g.level, res, sx.mean, {}, {}, {}};
        for (size_t c = 0; c < curves.size(); ++c) {
          const Summary s = summarise(values(g, runs, x, curves[c]));
          ens << "," << fmt(s.mean) << "," << fmt(s.mean - s.half_width) << "," << fmt(s.mean + s.half_width) << ","
              << s.n;
          pt.mean[c] = s.mean, pt.lo[c] = s.mean - s.half_width, pt.hi[c] = s.mean + s.half_width;
        }
        points.push_back(pt);
        ens << "\n";
      }
    }
  atomic_write(out_dir + "/ensemble.csv", ens.str());

  // Claims.
  const auto claims = judge_claims(plan, runs);
  std::ostringstream cl, md;
  cl << "claim,material,resolution,x_nominal,part,metric,group_a,group_b,n_a,n_b,mean_a,mean_b,diff,t,df,p,cohen_d,"
        "expected,verdict,single_layout\n";
  md << "# Study " << plan.spec.name << "\n\n" << plan.spec.description << "\n\n"
     << "Runs: " << plan.runs.size() << " (plan.csv). Claims at the driest state, Welch's two-sided t-test "
     << "(alpha 0.05; a group of one value, the dense tissue or the fresh porosity 1, is exact); "
     << "PASS/FAIL: significant in / against the claimed direction; INCONCLUSIVE: p >= 0.05. "
     << "Single layout: layout 0 of each level, judged as validation/checks.cpp judges the library cases.\n\n"
     << "| claim | material | k | X/X0 | test | verdict | single layout |\n|---|---|---|---|---|---|---|\n";
  for (const auto& v : claims) {
    std::string tests;
    for (const auto& p : v.parts) {
      const Summary sa = summarise(p.a), sb = summarise(p.b);
      cl << v.claim << "," << v.material << "," << v.resolution << "," << fmt(v.x_nominal) << "," << p.group_b << " vs "
         << p.group_a << "," << p.metric << "," << p.group_a << "," << p.group_b << "," << sa.n << "," << sb.n << ","
         << fmt(sa.mean) << "," << fmt(sb.mean) << "," << fmt(p.diff) << "," << fmt(p.t) << "," << fmt(p.df) << ","
         << fmt(p.p) << "," << fmt(p.cohen_d) << "," << (p.expected > 0 ? "+" : "-") << "," << p.verdict << ",\n";
      tests += (tests.empty() ? "" : "; ") + p.metric + " " + p.group_b + " vs " + p.group_a + ": diff " + fmt(p.diff) +
               ", p " + fmt(p.p) + ", d " + fmt(p.cohen_d) + " " + p.verdict;
    }
    cl << v.claim << "," << v.material << "," << v.resolution << "," << fmt(v.x_nominal) << ",all,,,,,,,,,,,,,,"
       << v.verdict << "," << v.single_layout << "\n";
    md << "| " << v.claim << " | " << v.material << " | " << v.resolution << " | " << fmt(v.x_nominal) << " | "
       << (tests.empty() ? "-" : tests) << " | " << v.verdict << " | " << v.single_layout << " |\n";
  }
  atomic_write(out_dir + "/claims.csv", cl.str());

  // Sensitivity.
  std::ostringstream se;
  se << "material,level,parameter,output,base_value,low_value,high_value,y_base,y_low,y_high,elasticity,method,layouts\n";
  const auto sens = sensitivities(plan, runs);
  md << "\n## Sensitivity at the driest state: (dy/y)/(dp/p)\n\n";
  if (!sens.empty()) md << "| material | level | parameter | output | elasticity | method |\n|---|---|---|---|---|---|\n";
  for (const auto& s : sens) {
    se << s.material << "," << s.level << "," << s.parameter << "," << s.output << "," << fmt(s.base_value) << ","
       << fmt(s.low_value) << "," << fmt(s.high_value) << "," << fmt(s.y_base) << "," << fmt(s.y_low) << ","
       << fmt(s.y_high) << "," << fmt(s.elasticity) << "," << s.method << "," << s.layouts << "\n";
    md << "| " << s.material << " | " << s.level << " | " << s.parameter << " | " << s.output << " | "
       << fmt(s.elasticity) << " | " << s.method << " |\n";
  }
  if (sens.empty()) md << "No parameter varied.\n";
  atomic_write(out_dir + "/sensitivity.csv", se.str());
  atomic_write(out_dir + "/summary.md", md.str());
  std::vector<TornadoBar> bars;
  for (const auto& s : sens) bars.push_back({s.material, s.level, s.parameter, s.output, s.elasticity});
  validation::write_figures(out_dir, study_figures(points, bars));
}

}  // namespace drycell::study
