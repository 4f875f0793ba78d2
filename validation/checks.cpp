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
  void add(const std::string& group, const std::string& check, const std::string& subject, bool applicable, bool pass,
           const std::string& measured, const std::string& expected, const std::string& tol, const std::string& reason) {
    CheckResult r;
    r.id = group + "-" + std::to_string(++n);
    r.group = group;
    r.check = check;
    r.subject = subject;
    r.verdict = !applicable ? "NOT APPLICABLE" : (pass ? "PASS" : "FAIL");
    r.measured = measured;
    r.expected = expected;
    r.tolerance = tol;
    r.reason = reason;
    r.required = cfg.required.count(group) > 0;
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

}  // namespace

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

std::vector<CheckResult> run_checks(const std::vector<CaseRun>& runs, const Reference& ref, const CheckConfig& cfg) {
  std::vector<CheckResult> out;
  Builder b{out, cfg};
  const std::string tol_c = "+-" + fmt(cfg.consistency_tol);

  // --- Numerical health, per case -----------------------------------------
  for (const auto& c : runs) {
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

    double wm = 0;
    std::string at = "-";
    bool any = false;
    for (const auto& s : c.states) {
      if (s.x_nominal >= 1.0 || !s.equilibrium) continue;
      any = true;
      const double d = s.x_measured - s.x_nominal;
      if (std::abs(d) > std::abs(wm)) wm = d, at = "X/X0=" + fmt(s.x_nominal) + " measured " + fmt(s.x_measured);
    }
    b.add("moisture", "measured X/X0 (fluid mass) close to the nominal state", c.name, any,
          std::abs(wm) <= cfg.moisture_tol, "worst " + fmt(wm) + " (" + at + ")", "nominal", "+-" + fmt(cfg.moisture_tol),
          "the turgor-controlled reading lets the cell keep the water the mechanics allows (MODEL.md 8)");
  }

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
      double xmin = 1;
      for (const auto* c : cs) {
        const StateRow* l = nullptr;
        for (const auto& s : c->states)
          if (s.equilibrium) l = &s;
        if (!l) continue;
        xmin = std::min(xmin, l->x_nominal);
        measured += (measured.empty() ? "" : "; ") + c->variant + " " + fmt(mit->second(*l), 3) + "@" + fmt(l->x_nominal, 2);
      }
      const bool reach = xmin <= p.x + 0.05;
      b.add("endpoint", p.quantity + " at X/X0=" + fmt(p.x) + " against " + p.source, p.material + " " + scene, reach,
            false, measured.empty() ? "no equilibrium states" : measured, fmt(p.value) + " (" + p.kind + ")", "+-0.05",
            reach ? "stated as 'about': +-0.05 allowed"
                  : "the model sweep ends at X/X0=" + fmt(xmin) + "; the point is at " + fmt(p.x) + ": no comparison without extrapolation");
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
  for (const std::string mat : {"apple", "grape"}) {
    auto dense = select(runs, mat, "tissue", "dense");
    auto porous = select(runs, mat, "tissue", "porous");
    std::vector<const CaseRun*> both = dense;
    both.insert(both.end(), porous.begin(), porous.end());
    const double x = lowest_common(both);
    const std::string at = "at X/X0=" + fmt(x);
    // Claim 1
    {
      bool ok = !dense.empty() && !porous.empty() && x > 0 && x < 1;
      std::string m;
      if (ok) {
        const double d = value_at(dense[0], x, A);
        m = "dense " + fmt(d);
        for (const auto* c : porous) {
          const double v = value_at(c, x, A);
          m += "; " + c->variant + " " + fmt(v);
          ok = ok && v > d;
        }
      }
      b.add("claim", claim_text(1), mat + " tissues " + at, !dense.empty() && !porous.empty() && x > 0 && x < 1, ok,
            m.empty() ? "-" : m, "every porous A/A0 > dense", "strict", "paper conclusion 1");
    }
    // Claim 2 and 3
    {
      bool ok = !porous.empty() && x > 0 && x < 1;
      std::string m;
      for (const auto* c : porous) {
        const double v = value_at(c, x, pore);
        m += (m.empty() ? "" : "; ") + c->variant + " " + fmt(v);
        ok = ok && v < 1.0;
      }
      b.add("claim", claim_text(2), mat + " porous tissues " + at, !porous.empty() && x > 0 && x < 1, ok,
            m.empty() ? "-" : m, "pore A/A0 < 1", "strict", "paper conclusion 2");
      const CaseRun *lo = nullptr, *hi = nullptr;
      for (const auto* c : porous) {
        if (!lo || c->variant < lo->variant) lo = c;
        if (!hi || c->variant > hi->variant) hi = c;
      }
      const bool app3 = lo && hi && lo != hi && x > 0 && x < 1;
      const double vlo = app3 ? value_at(lo, x, pore) : NAN, vhi = app3 ? value_at(hi, x, pore) : NAN;
      b.add("claim", claim_text(3), mat + " " + at, app3, vhi > vlo,
            app3 ? hi->variant + " " + fmt(vhi) + " vs " + lo->variant + " " + fmt(vlo) : "-",
            "pore A/A0 higher at higher porosity", "strict", "paper conclusion 3");
      // Claim 5
      bool ok5 = app3;
      std::string m5;
      for (const auto* c : porous) {
        const double v = value_at(c, x, por);
        m5 += (m5.empty() ? "" : "; ") + c->variant + " " + fmt(v);
        ok5 = ok5 && v < 1.0;
      }
      const double plo = app3 ? value_at(lo, x, por) : NAN, phi = app3 ? value_at(hi, x, por) : NAN;
      ok5 = ok5 && plo < phi;
      b.add("claim", claim_text(5), mat + " " + at, app3, ok5, m5.empty() ? "-" : m5,
            "porosity/porosity0 < 1, lowest for the least porous", "strict", "paper conclusion 5");
      // Claim 7
      double pmin = 1e9, pmax = -1e9;
      for (const auto* c : both) {
        const double v = value_at(c, x, P);
        if (std::isfinite(v)) pmin = std::min(pmin, v), pmax = std::max(pmax, v);
      }
      const bool app7 = both.size() >= 2 && x > 0 && x < 1 && pmax >= pmin;
      b.add("claim", claim_text(7), mat + " tissues " + at, app7, pmax - pmin <= cfg.perimeter_spread,
            app7 ? "P/P0 spread " + fmt(pmax - pmin) + " (" + fmt(pmin) + " to " + fmt(pmax) + ")" : "-",
            "spread across porosities", fmt(cfg.perimeter_spread),
            "'hardly affected': 2 points, small against the ~15 % perimeter drop expected at X/X0=0.3 (MODEL.md 11)");
    }
  }
  // Claim 4: grape shrinks more than apple, variant by variant.
  {
    std::string m;
    bool ok = true, app = false;
    for (const auto& g : runs) {
      if (g.material != "grape") continue;
      for (const auto& a : runs) {
        if (a.material != "apple" || a.scene != g.scene || a.variant != g.variant || a.resolution != g.resolution) continue;
        const double x = lowest_common({&a, &g});
        if (!(x > 0 && x < 1)) continue;
        app = true;
        const double va = value_at(&a, x, A), vg = value_at(&g, x, A);
        ok = ok && vg < va;
        m += (m.empty() ? "" : "; ") + g.scene.substr(0, 6) + " " + g.variant + " grape " + fmt(vg) + " apple " + fmt(va);
      }
    }
    b.add("claim", claim_text(4), "grape vs apple, same case, lowest common state", app, ok, m.empty() ? "-" : m,
          "grape A/A0 < apple A/A0", "strict", "paper conclusion 4 (higher a/b in grape)");
  }
  // Claim 6: apple dense tissue directions.
  {
    auto dense = select(runs, "apple", "tissue", "dense");
    const bool app = !dense.empty();
    std::string m;
    bool ok = app;
    const std::vector<std::pair<std::string, std::string>> want = {
        {"A/A0", "decreasing"}, {"D/D0", "decreasing"}, {"P/P0", "decreasing"},
        {"R/R0", "decreasing"}, {"C/C0", "decreasing"}, {"EL/EL0", "increasing"}};
    if (app)
      for (const auto& [q, d] : want) {
        const double ch = change_over(*dense[0], metrics().at(q), 0, false);
        const std::string got = direction(ch, 0.0);
        ok = ok && got == d;
        m += (m.empty() ? "" : "; ") + q + " " + fmt(ch, 2);
      }
    b.add("claim", claim_text(6), "apple dense tissue", app, ok, m.empty() ? "-" : m,
          "A D P R C decrease, EL increases", "sign of the change", "paper section 4.1");
  }
  return out;
}

}  // namespace drycell::validation
