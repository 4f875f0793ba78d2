#include "checks.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

namespace drycell::validation {
namespace {

std::string fmt(double v, int prec = 3) {
  if (!std::isfinite(v)) return "nan";
  std::ostringstream o;
  o.precision(prec);
  o << v;
  return o.str();
}

struct Builder {
  std::vector<CheckResult>& out;
  const CheckConfig& cfg;
  int n = 0;
  std::string group_suffix;  // appended to every group while set (cases of the other reading)
  void add(const std::string& group, const std::string& check, const std::string& subject, bool applicable, bool pass,
           const std::string& measured, const std::string& expected, const std::string& tol, const std::string& reason) {
    add_verdict(group, check, subject, !applicable ? "NOT APPLICABLE" : (pass ? "PASS" : "FAIL"), measured, expected,
                tol, reason);
  }
  void add_verdict(const std::string& group, const std::string& check, const std::string& subject,
                   const std::string& verdict, const std::string& measured, const std::string& expected,
                   const std::string& tol, const std::string& reason) {
    CheckResult r;
    r.group = group + group_suffix;
    r.id = r.group + "-" + std::to_string(++n);
    r.check = check;
    r.subject = subject;
    r.verdict = verdict;
    r.measured = measured;
    r.expected = expected;
    r.tolerance = tol;
    r.reason = reason;
    r.required = cfg.required.count(r.group) > 0;
    out.push_back(r);
  }
};

using Metric = std::function<double(const StateRow&)>;

const std::map<std::string, Metric>& metrics() {
  static const std::map<std::string, Metric> m = {
      {"A/A0", [](const StateRow& r) { return r.A; }},   {"D/D0", [](const StateRow& r) { return r.D; }},
      {"P/P0", [](const StateRow& r) { return r.P; }},   {"R/R0", [](const StateRow& r) { return r.R; }},
      {"EL/EL0", [](const StateRow& r) { return r.EL; }}, {"C/C0", [](const StateRow& r) { return r.C; }},
      {"total porosity", [](const StateRow& r) { return r.porosity_norm; }},
      {"porosity/porosity0", [](const StateRow& r) { return r.porosity_norm; }},
  };
  return m;
}

// Lowest nominal state every listed case reached in equilibrium.
double lowest_common(const std::vector<const CaseRun*>& cs) {
  double best = -1;
  if (cs.empty()) return best;
  for (const auto& s : cs.front()->states) {
    bool all = s.equilibrium;
    for (const auto* c : cs) {
      const StateRow* r = c->at(s.x_nominal);
      all = all && r && r->equilibrium;
    }
    if (all) best = best < 0 ? s.x_nominal : std::min(best, s.x_nominal);
  }
  return best;
}

std::vector<const CaseRun*> select(const std::vector<CaseRun>& runs, const std::string& material,
                                   const std::string& scene, const std::string& variant_prefix = "") {
  std::vector<const CaseRun*> out;
  for (const auto& r : runs)
    if (r.material == material && r.scene == scene && r.variant.rfind(variant_prefix, 0) == 0) out.push_back(&r);
  return out;
}

// Change of a metric over drying: value at the lowest state in range minus at X = 1.
double change_over(const CaseRun& c, const Metric& m, double x_min, bool final_stage) {
  std::vector<const StateRow*> rows;
  for (const auto& s : c.states)
    if (s.equilibrium && s.x_nominal >= x_min - 1e-9) rows.push_back(&s);
  if (rows.size() < 2) return NAN;
  if (final_stage) return m(*rows.back()) - m(*rows[rows.size() - 2]);
  return m(*rows.back()) - m(*rows.front());
}

// Standard error of the mean over the finite entries (NaN below two).
double standard_error(const std::vector<double>& v) {
  double s = 0, s2 = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x, s2 += x * x, ++n;
  if (n < 2) return NAN;
  const double mean = s / n, var = std::max(0.0, (s2 - n * mean * mean) / (n - 1));
  return std::sqrt(var / n);
}

// The scatter behind a tissue mean at state x: per cell for the cell
// metrics, per pore for the pore metric (0 where there is one sample only,
// a single cell: then only the resolution term can give a margin).
double scatter_of(const CaseRun* c, double x, const std::string& metric) {
  const StateRow* r = c->at(x);
  if (!r) return NAN;
  if (metric == "pore A/A0") return standard_error(r->pore_A_norm_each);
  const auto it = r->cell_norm.find(metric);
  return it == r->cell_norm.end() ? NAN : standard_error(it->second);
}

// The same case at another resolution in these runs, at the same state:
// how far the metric moves with resolution is noise a claim must exceed.
double resolution_spread(const std::vector<CaseRun>& runs, const CaseRun* c, double x, const Metric& m) {
  const StateRow* r = c->at(x);
  if (!r || !r->equilibrium) return 0;
  double spread = 0;
  for (const auto& o : runs)
    if (&o != c && o.material == c->material && o.scene == c->scene && o.variant == c->variant &&
        o.resolution != c->resolution)
      if (const StateRow* q = o.at(x); q && q->equilibrium) spread = std::max(spread, std::abs(m(*q) - m(*r)));
  return spread;
}

}  // namespace

EndpointValue value_at_moisture(const CaseRun& c, const std::function<double(const StateRow&)>& m, double x) {
  std::vector<std::pair<double, double>> pts;  // (measured X/X0, value), equilibrium states, in sweep order
  for (const auto& s : c.states)
    if (s.equilibrium && std::isfinite(s.x_measured) && std::isfinite(m(s))) pts.emplace_back(s.x_measured, m(s));
  EndpointValue out;
  if (pts.size() < 2) return out;
  for (size_t k = 1; k < pts.size(); ++k) {
    const auto [x0, v0] = pts[k - 1];
    const auto [x1, v1] = pts[k];
    if ((x - x0) * (x - x1) <= 0 && x0 != x1) {
      out.value = v0 + (v1 - v0) * (x - x0) / (x1 - x0);
      return out;
    }
  }
  const auto [xa, va] = pts[pts.size() - 2];
  const auto [xb, vb] = pts.back();
  if (xa == xb || x > xb) return out;
  // No further than the sweep itself reaches: a line through two turgid
  // states at X/X0 0.85 says nothing about 0.01.
  out.from_x = xb;
  if (xb - x > pts.front().first - xb) {
    out.too_far = true;
    return out;
  }
  out.value = vb + (vb - va) * (x - xb) / (xb - xa);
  out.extrapolated = true;
  out.from_x = xb;
  return out;
}

Margin noise_margin(double scatter_a, double scatter_b, double resolution) {
  Margin mg;
  const double a = std::isfinite(scatter_a) ? scatter_a : 0, b = std::isfinite(scatter_b) ? scatter_b : 0;
  mg.scatter = 2.0 * std::sqrt(a * a + b * b);
  mg.resolution = resolution;
  mg.value = std::max(mg.scatter, mg.resolution);
  return mg;
}

std::string judge(double excess, const Margin& m) {
  if (!std::isfinite(excess)) return "NOT APPLICABLE";
  if (std::abs(excess) <= m.value) return "INCONCLUSIVE";
  return excess > 0 ? "PASS" : "FAIL";
}

std::string combine(const std::vector<std::string>& verdicts) {
  if (verdicts.empty()) return "NOT APPLICABLE";
  bool inc = false, na = false;
  for (const auto& v : verdicts) {
    if (v == "FAIL") return "FAIL";
    inc = inc || v == "INCONCLUSIVE";
    na = na || v == "NOT APPLICABLE";
  }
  return inc ? "INCONCLUSIVE" : (na ? "NOT APPLICABLE" : "PASS");
}

std::string direction(double change, double flat) {
  if (!std::isfinite(change)) return "unknown";
  if (std::abs(change) <= flat) return "constant";
  return change < 0 ? "decreasing" : "increasing";
}

bool direction_matches(const std::string& lit, const std::string& model) {
  if (lit.find("slightly decreasing") != std::string::npos) return model == "decreasing" || model == "constant";
  // The first direction word states the trend ("increasing linearly ... then constant" is increasing).
  size_t best = std::string::npos;
  std::string word;
  for (const char* w : {"increasing", "decreasing", "constant", "unchanged"}) {
    const size_t at = lit.find(w);
    if (at < best) best = at, word = w;
  }
  if (word == "unchanged") word = "constant";
  return !word.empty() && model == word;
}

std::vector<CheckResult> run_checks(const std::vector<CaseRun>& all_runs, const Reference& ref, const CheckConfig& cfg) {
  std::vector<CheckResult> out;
  Builder b{out, cfg};
  const std::string tol_c = "+-" + fmt(cfg.consistency_tol);

  // --- Numerical health, per case -----------------------------------------
  // Cases of the other drying reading run beside the judged ones for the
  // report's side-by-side comparison: their health is reported in groups of
  // their own ("<group>_other_reading"), findings that do not fail the
  // profile, so a profile is judged on the reading it names.
  for (const auto& c : all_runs) {
    const bool other = c.reading != cfg.judged_reading;
    b.group_suffix = other ? "_other_reading" : "";
    double worst = 0;
    std::string where = "-";
    int n = 0;
    for (const auto& s : c.states)
      for (size_t k = 0; k < s.cell_consistency.size(); ++k)
        if (std::isfinite(s.cell_consistency[k])) {
          ++n;
          if (std::abs(s.cell_consistency[k]) > std::abs(worst)) {
            worst = s.cell_consistency[k];
            where = "X/X0=" + fmt(s.x_nominal) + " cell " + std::to_string(k);
          }
        }
    b.add("consistency", "SPH zeroth-order consistency error per cell and state", c.name, n > 0,
          std::abs(worst) <= cfg.consistency_tol, "worst " + fmt(worst) + " (" + where + ")", "0", tol_c,
          "paper keeps it within +-3 %; measure: mean over fluid particles with full kernel support of sum V W - 1");

    // The consistency sum can look right while the fluid is in pairs (a
    // diffusion bias cancelling the pairs' excess: docs/consistency.md), so
    // the fluid's order is judged on its own.
    double worst_nn = INFINITY;
    std::string where_nn = "-";
    for (const auto& s : c.states)
      for (size_t k = 0; k < s.cell_nearest_ratio.size(); ++k)
        if (s.cell_nearest_ratio[k] < worst_nn)
          worst_nn = s.cell_nearest_ratio[k], where_nn = "X/X0=" + fmt(s.x_nominal) + " cell " + std::to_string(k);
    b.add("fluid_order", "fluid not clumped: nearest-neighbour distance over spacing, per cell and state", c.name,
          std::isfinite(worst_nn), worst_nn >= cfg.nearest_ratio_min, "lowest " + fmt(worst_nn) + " (" + where_nn + ")",
          ">= " + fmt(cfg.nearest_ratio_min), "cell mean",
          "a regular fluid gives 0.8-0.9 and random points 0.5; pairs of particles count W(0) twice in every SPH sum");

    std::string failed;
    for (const auto& s : c.states)
      if (!s.equilibrium) failed += (failed.empty() ? "" : "; ") + ("X/X0=" + fmt(s.x_nominal) + " " + s.stop_reason);
    const int missing = c.expected_states - static_cast<int>(c.states.size());
    if (missing > 0) failed += (failed.empty() ? "" : "; ") + std::to_string(missing) + " state(s) not run";
    b.add("equilibrium", "turgor equilibrium reached at every state", c.name, true, failed.empty(),
          failed.empty() ? std::to_string(c.states.size()) + "/" + std::to_string(c.expected_states) + " states"
                         : failed,
          "all states", "criteria D12",
          "each state is quasi-static: metrics are only meaningful at equilibrium");

    std::string unstable;
    for (const auto& s : c.states)
      if (s.stop_reason == "unstable") unstable = "X/X0=" + fmt(s.x_nominal) + ": " + s.diagnostic;
    b.add("containment", "no fluid crossed a wall; no cells interpenetrated; no NaN", c.name, true, unstable.empty(),
          unstable.empty() ? "no guard fired" : unstable, "none", "checked every check_interval steps",
          "the stability guard tests every fluid particle against its wall polygon and every wall particle against the other cells");

    double mb = 0;
    for (const auto& s : c.states) mb = std::max(mb, std::abs(s.mass_balance));
    b.add("mass_balance", "fluid mass = start + integrated transfer", c.name, !c.states.empty(),
          mb <= cfg.mass_balance_tol, "max abs error " + fmt(mb), "0", fmt(cfg.mass_balance_tol),
          "the integrator adds exactly what it integrates: anything above round-off is lost or created mass");

    // The moisture the dried cells hold. Under prescribed moisture (the
    // paper's protocol) it must be the nominal X/X0: every other verdict is
    // read against it. Under the turgor-controlled reading it follows from
    // the mechanics; the same comparison is a finding there (own group).
    double wm = 0;
    std::string at = "-";
    bool any = false;
    for (const auto& s : c.states) {
      if (s.x_nominal >= 1.0 || !s.equilibrium) continue;
      any = true;
      const double d = s.x_measured - s.x_nominal;
      if (std::abs(d) > std::abs(wm) || !std::isfinite(d)) wm = d, at = "X/X0=" + fmt(s.x_nominal) + " measured " + fmt(s.x_measured, 4);
    }
    const bool prescribed = c.reading != "turgor_controlled";
    b.add(prescribed ? "moisture" : "moisture_turgor",
          "measured X/X0 (fluid mass / fresh fluid mass) equals the nominal state", c.name, any,
          std::abs(wm) <= cfg.moisture_tol, "worst " + fmt(wm) + " (" + at + ")", "nominal",
          "+-" + fmt(cfg.moisture_tol),
          prescribed ? "the paper's moisture-content approach: a dried state holds the water of its X/X0"
                     : "turgor-controlled reading: the cell keeps the water the mechanics allows (a finding, not required)");
  }

  b.group_suffix.clear();
  // Literature and the paper's claims are judged on the profile's reading only.
  std::vector<CaseRun> runs;
  for (const auto& c : all_runs)
    if (c.reading == cfg.judged_reading) runs.push_back(c);

  // --- Literature: directions --------------------------------------------
  for (const auto& t : ref.trends) {
    const auto mit = metrics().find(t.quantity);
    if (mit == metrics().end()) continue;
    const bool porosity = t.quantity == "total porosity";
    const bool final_stage = t.x_range.find("final") != std::string::npos;
    double x_min = 0;
    if (t.x_range.find("-") != std::string::npos && t.x_range.find("whole") == std::string::npos)
      x_min = std::strtod(t.x_range.substr(t.x_range.find('-') + 1).c_str(), nullptr);
    for (const std::string scene : {"tissue", "single_cell"}) {
      if (porosity && scene == "single_cell") continue;
      auto cs = select(runs, t.material, scene, porosity ? "porous" : "");
      if (cs.empty()) continue;
      std::string measured;
      bool all = true, applicable = false;
      for (const auto* c : cs) {
        const double ch = change_over(*c, mit->second, x_min, final_stage);
        const std::string d = direction(ch, cfg.flat);
        if (d == "unknown") continue;
        applicable = true;
        all = all && direction_matches(t.direction, d);
        measured += (measured.empty() ? "" : "; ") + c->variant + " " + fmt(ch, 2) + " " + d;
      }
      b.add("trend", t.quantity + " direction against " + t.source, t.material + " " + scene, applicable, all,
            measured.empty() ? "no equilibrium states" : measured, t.direction + " (" + t.x_range + ")",
            "change over " + std::string(final_stage ? "last step" : "range") + "; abs(change) <= " + fmt(cfg.flat) + " is constant",
            porosity ? "open pores only: the paper itself predicts porosity falls where experiments see it rise"
                     : "direction stated in the source's abstract");
    }
  }

  // --- Literature: points --------------------------------------------------
  for (const auto& p : ref.points) {
    const auto mit = metrics().find(p.quantity);
    if (p.x >= 1.0) {
      // Fresh absolute values against the fresh model cells (mean over cells).
      const std::map<std::string, std::function<double(const StateRow&)>> abs_metric = {
          {"A_um2", [](const StateRow& r) { return r.mean_A_um2; }}, {"D_um", [](const StateRow& r) { return r.mean_D_um; }},
          {"P_um", [](const StateRow& r) { return r.mean_P_um; }},   {"R", [](const StateRow& r) { return r.mean_R; }},
          {"EL", [](const StateRow& r) { return r.mean_EL; }},       {"C", [](const StateRow& r) { return r.mean_C; }}};
      const auto am = abs_metric.find(p.quantity);
      if (am == abs_metric.end()) continue;
      for (const std::string scene : {"tissue", "single_cell"}) {
        std::string measured;
        bool ok = true, app = false;
        for (const auto* c : select(runs, p.material, scene)) {
          const StateRow* f = c->at(1.0);
          if (!f || !f->equilibrium || f->cell_consistency.empty()) continue;
          app = true;
          const double v = am->second(*f);
          ok = ok && std::abs(v - p.value) <= cfg.shape_band * std::abs(p.value);
          measured += (measured.empty() ? "" : "; ") + c->variant + " " + fmt(v, 3);
          if (scene == "single_cell") break;  // every single-cell case has the same fresh state
        }
        b.add("fresh_shape", p.quantity + " of the fresh cell against " + p.source, p.material + " " + scene, app, ok,
              measured.empty() ? "no fresh state" : measured, fmt(p.value) + " (" + p.kind + ")",
              "+-" + fmt(cfg.shape_band * 100) + " %",
              "stated without uncertainty; a 10 % band flags only differences a reader would call large. The model's cells start as regular hexagons");
      }
      continue;
    }
    if (mit == metrics().end()) continue;
    for (const std::string scene : {"tissue", "single_cell"}) {
      auto cs = select(runs, p.material, scene);
      if (cs.empty()) continue;
      std::string measured;
      std::vector<std::string> verdicts;
      bool extrapolated = false;
      for (const auto* c : cs) {
        const EndpointValue e = value_at_moisture(*c, mit->second, p.x);
        if (e.too_far)
          measured += (measured.empty() ? "" : "; ") + c->variant + " ends at X/X0 " + fmt(e.from_x, 3) +
                      ": too far to extrapolate";
        if (!std::isfinite(e.value)) continue;
        extrapolated = extrapolated || e.extrapolated;
        verdicts.push_back(std::abs(e.value - p.value) <= cfg.endpoint_band ? "PASS" : "FAIL");
        measured += (measured.empty() ? "" : "; ") + c->variant + " " + fmt(e.value, 3) +
                    (e.extrapolated ? " (extrapolated from X/X0 " + fmt(e.from_x, 3) + ")" : "");
      }
      b.add_verdict("endpoint", p.quantity + " at X/X0=" + fmt(p.x) + " against " + p.source,
                    p.material + " " + scene, combine(verdicts), measured.empty() ? "no equilibrium states" : measured,
                    fmt(p.value) + " (" + p.kind + ")", "+-" + fmt(cfg.endpoint_band),
                    extrapolated ? "EXTRAPOLATED: the sweep ends above X/X0=" + fmt(p.x) +
                                       "; linear in measured X/X0 through its last two equilibrium states, "
                                       "never further than the sweep's own span"
                                 : "interpolated linearly in measured X/X0; stated as 'about': +-" +
                                       fmt(cfg.endpoint_band));
    }
  }

  // --- Literature: digitised curves ---------------------------------------
  if (ref.curves.empty()) {
    b.add("curve", "RMS against digitised literature curves", "all", false, false, "-", "-", "-",
          "no digitised curve in reference_data/curves: end points and directions are used instead");
  }
  for (const auto& cv : ref.curves) {
    const auto mit = metrics().find(cv.quantity);
    if (mit == metrics().end()) continue;
    for (const auto* c : select(runs, cv.material, "tissue")) {
      double ss = 0, band = 0;
      int n = 0;
      for (const auto& s : c->states) {
        const double v = cv.at(s.x_nominal);
        if (!s.equilibrium || !std::isfinite(v)) continue;
        ss += std::pow(mit->second(s) - v, 2);
        ++n;
      }
      for (double bd : cv.band)
        if (std::isfinite(bd)) band = std::max(band, bd);
      const double tol = band > 0 ? band : 0.05;
      const double rms = n ? std::sqrt(ss / n) : NAN;
      b.add("curve", cv.quantity + " RMS against " + cv.source + " " + cv.figure, c->name, n > 0, rms <= tol,
            "RMS " + fmt(rms) + " over " + std::to_string(n) + " states", "curve " + cv.file, fmt(tol),
            band > 0 ? "the curve's own band" : "no band given: 0.05 allowed");
    }
  }

  // --- The paper's claims about its model ---------------------------------
  // Each claim compares means at the lowest state every case compared
  // reached; the difference must exceed the noise margin (noise_margin:
  // cell or pore scatter, or the same comparison at another resolution), or
  // the verdict is INCONCLUSIVE. X/X0 is nominal here and held by the cells
  // under prescribed moisture (the moisture check says whether it is).
  auto value_at = [](const CaseRun* c, double x, const Metric& m) {
    const StateRow* r = c->at(x);
    return r && r->equilibrium ? m(*r) : NAN;
  };
  const Metric A = metrics().at("A/A0"), P = metrics().at("P/P0");
  const Metric pore = [](const StateRow& r) { return r.pore_A_norm; };
  const Metric por = [](const StateRow& r) { return r.porosity_norm; };
  auto claim_text = [&](int id) {
    for (const auto& [k, t] : ref.claims)
      if (k == id) return t;
    return std::string("claim ") + std::to_string(id);
  };
  // "a exceeds b" for one metric, with its margin, as text and verdict.
  struct Comparison {
    std::string verdict, text;
    double margin = 0;
  };
  auto exceeds = [&](const CaseRun* a, const CaseRun* b, double x, const Metric& m, const std::string& name) {
    Comparison cmp;
    const double va = value_at(a, x, m), vb = value_at(b, x, m);
    const double res = std::max(resolution_spread(runs, a, x, m), resolution_spread(runs, b, x, m));
    const Margin mg = noise_margin(scatter_of(a, x, name), scatter_of(b, x, name), res);
    cmp.verdict = judge(va - vb, mg);
    cmp.margin = mg.value;
    cmp.text = a->variant + " " + fmt(va, 4) + " vs " + b->variant + " " + fmt(vb, 4) + " (margin " + fmt(mg.value, 2) +
               ": " + cmp.verdict + ")";
    return cmp;
  };
  const std::string margin_text = "difference beyond 2 x combined standard error over cells (pores), or beyond the "
                                  "same difference's change with resolution; else INCONCLUSIVE";
  for (const std::string mat : {"apple", "grape"}) {
    auto dense = select(runs, mat, "tissue", "dense");
    auto porous = select(runs, mat, "tissue", "porous");
    std::vector<const CaseRun*> both = dense;
    both.insert(both.end(), porous.begin(), porous.end());
    const double x = lowest_common(both);
    const std::string at = "at X/X0=" + fmt(x);
    const bool dried = x > 0 && x < 1;
    // Claim 1: every porous tissue keeps more area than the dense one.
    {
      std::vector<std::string> v;
      std::string m;
      if (dried && !dense.empty())
        for (const auto* c : porous) {
          const Comparison cmp = exceeds(c, dense[0], x, A, "A/A0");
          v.push_back(cmp.verdict);
          m += (m.empty() ? "" : "; ") + cmp.text;
        }
      b.add_verdict("claim", claim_text(1), mat + " tissues " + at, combine(v), m.empty() ? "-" : m,
                    "every porous A/A0 > dense", margin_text, "paper conclusion 1");
    }
    // Claim 2: every pore shrinks (pore A/A0 below 1 beyond its scatter).
    const CaseRun *lo = nullptr, *hi = nullptr;
    for (const auto* c : porous) {
      if (!lo || c->variant < lo->variant) lo = c;
      if (!hi || c->variant > hi->variant) hi = c;
    }
    {
      std::vector<std::string> v;
      std::string m;
      if (dried)
        for (const auto* c : porous) {
          const double val = value_at(c, x, pore);
          const Margin mg = noise_margin(scatter_of(c, x, "pore A/A0"), 0, resolution_spread(runs, c, x, pore));
          v.push_back(judge(1.0 - val, mg));
          m += (m.empty() ? "" : "; ") + c->variant + " " + fmt(val, 4) + " (margin " + fmt(mg.value, 2) + ")";
        }
      b.add_verdict("claim", claim_text(2), mat + " porous tissues " + at, combine(v), m.empty() ? "-" : m,
                    "pore A/A0 < 1", margin_text, "paper conclusion 2");
    }
    // Claim 3: pores of the most porous tissue shrink less than those of the least.
    {
      const bool app = dried && lo && hi && lo != hi;
      const Comparison cmp = app ? exceeds(hi, lo, x, pore, "pore A/A0") : Comparison{"NOT APPLICABLE", "-", 0};
      b.add_verdict("claim", claim_text(3), mat + " " + at, cmp.verdict, cmp.text,
                    "pore A/A0 higher at higher porosity", margin_text, "paper conclusion 3");
    }
    // Claim 5: porosity falls, fastest in the least porous tissue. Porosity
    // is one number a tissue; its scatter is taken as the pore-area scatter
    // relative to the mean pore area.
    {
      std::vector<std::string> v;
      std::string m;
      auto por_scatter = [&](const CaseRun* c) {
        const double mean = value_at(c, x, pore);
        return value_at(c, x, por) * scatter_of(c, x, "pore A/A0") / mean;
      };
      if (dried && lo && hi && lo != hi) {
        for (const auto* c : porous) {
          const Margin mg = noise_margin(por_scatter(c), 0, resolution_spread(runs, c, x, por));
          v.push_back(judge(1.0 - value_at(c, x, por), mg));
          m += (m.empty() ? "" : "; ") + c->variant + " " + fmt(value_at(c, x, por), 4);
        }
        const Margin mg = noise_margin(por_scatter(lo), por_scatter(hi),
                                       std::max(resolution_spread(runs, lo, x, por), resolution_spread(runs, hi, x, por)));
        const double d = value_at(hi, x, por) - value_at(lo, x, por);
        v.push_back(judge(d, mg));
        m += "; " + hi->variant + " - " + lo->variant + " " + fmt(d, 2) + " (margin " + fmt(mg.value, 2) + ")";
      }
      b.add_verdict("claim", claim_text(5), mat + " " + at, combine(v), m.empty() ? "-" : m,
                    "porosity/porosity0 < 1, lowest for the least porous", margin_text, "paper conclusion 5");
    }
    // Claim 7: the perimeter hardly depends on porosity (spread below 2 points).
    {
      double pmin = 1e9, pmax = -1e9, worst_scatter = 0;
      for (const auto* c : both) {
        const double v = value_at(c, x, P);
        if (std::isfinite(v)) pmin = std::min(pmin, v), pmax = std::max(pmax, v);
        const double sc = scatter_of(c, x, "P/P0");
        if (std::isfinite(sc)) worst_scatter = std::max(worst_scatter, sc);
      }
      const bool app = both.size() >= 2 && dried && pmax >= pmin;
      const Margin mg = noise_margin(worst_scatter, worst_scatter, 0);
      b.add_verdict("claim", claim_text(7), mat + " tissues " + at,
                    app ? judge(cfg.perimeter_spread - (pmax - pmin), mg) : "NOT APPLICABLE",
                    app ? "P/P0 spread " + fmt(pmax - pmin) + " (" + fmt(pmin) + " to " + fmt(pmax) + "; margin " +
                              fmt(mg.value, 2) + ")"
                        : "-",
                    "spread across porosities below " + fmt(cfg.perimeter_spread), margin_text,
                    "'hardly affected': 2 points, small against the ~15 % perimeter drop expected at X/X0=0.3");
    }
  }
  // Claim 4: grape shrinks more than apple, case by case.
  {
    std::vector<std::string> v;
    std::string m;
    for (const auto& g : runs) {
      if (g.material != "grape") continue;
      for (const auto& a : runs) {
        if (a.material != "apple" || a.scene != g.scene || a.variant != g.variant || a.resolution != g.resolution) continue;
        const double x = lowest_common({&a, &g});
        if (!(x > 0 && x < 1)) continue;
        const Comparison cmp = exceeds(&a, &g, x, A, "A/A0");
        v.push_back(cmp.verdict);
        m += (m.empty() ? "" : "; ") + g.scene.substr(0, 6) + " " + g.variant + " @" + fmt(x) + ": apple " +
             fmt(value_at(&a, x, A), 4) + " grape " + fmt(value_at(&g, x, A), 4) + " (" + cmp.verdict + ")";
      }
    }
    b.add_verdict("claim", claim_text(4), "grape vs apple, same case, lowest common state", combine(v),
                  m.empty() ? "-" : m, "grape A/A0 < apple A/A0", margin_text, "paper conclusion 4 (higher a/b in grape)");
  }
  // Claim 6: apple dense tissue directions, each change against its cell scatter.
  {
    auto dense = select(runs, "apple", "tissue", "dense");
    std::vector<std::string> v;
    std::string m;
    const std::vector<std::pair<std::string, double>> want = {{"A/A0", -1}, {"D/D0", -1}, {"P/P0", -1},
                                                              {"R/R0", -1}, {"C/C0", -1}, {"EL/EL0", +1}};
    if (!dense.empty())
      for (const auto& [q, sign] : want) {
        const double ch = change_over(*dense[0], metrics().at(q), 0, false);
        const StateRow* last = nullptr;
        for (const auto& s : dense[0]->states)
          if (s.equilibrium) last = &s;
        const double sc = last ? scatter_of(dense[0], last->x_nominal, q) : NAN;
        const Margin mg = noise_margin(sc, 0, 0);
        const std::string vq = judge(sign * ch, mg);
        v.push_back(vq);
        m += (m.empty() ? "" : "; ") + q + " " + fmt(ch, 2) + " (" + vq + ")";
      }
    b.add_verdict("claim", claim_text(6), "apple dense tissue", combine(v), m.empty() ? "-" : m,
                  "A D P R C decrease, EL increases", "change beyond 2 x standard error over cells at the last state",
                  "paper section 4.1");
  }
  return out;
}

}  // namespace drycell::validation
