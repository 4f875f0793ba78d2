// The paper's claims about its model (reference_data/paper_claims.csv), one
// unit each. A claim compares means at the lowest state every case compared
// reached; the difference must exceed the noise margin (noise_margin: cell or
// pore scatter, the same comparison at another resolution, its move with the
// step in a step twin), or the verdict is INCONCLUSIVE (also when none of
// those was measured). X/X0 is nominal here and held by the cells under
// prescribed moisture (the moisture check says whether it is).
#include <algorithm>
#include <functional>
#include <cmath>

#include "case_set.hpp"
#include "measures.hpp"

namespace drycell::validation::units {
using namespace measures;

namespace {
const Metric& area() { return metrics().at("A/A0"); }
double pore(const StateRow& r) { return r.pore_A_norm; }
double por(const StateRow& r) { return r.porosity_norm; }
// The series a claim about pores is judged on: those with porous tissues
// (a resolution at which only the dense tissue ran compares nothing), or the
// first one, to say NOT APPLICABLE, if none has any.
std::vector<const Series*> porous_series(const std::vector<Series>& all) {
  std::vector<const Series*> out;
  for (const auto& s : all)
    if (!s.porous.empty()) out.push_back(&s);
  if (out.empty()) out.push_back(&all.front());
  return out;
}
// A series' row names its resolution only where the claim judges several.
std::string of(size_t judged, const Series& s, const std::string& subject) {
  return judged > 1 ? subject + " (" + s.resolution + ")" : subject;
}
// Runs a pore claim on each series it judges: f(series, every series of the
// material, the row's subject from its text).
using Subject = std::function<std::string(const std::string&)>;
void each_porous_series(const CheckInput& in, const std::string& material,
                        const std::function<void(const Series&, const std::vector<Series>&, const Subject&)>& f) {
  const auto all = series_by_resolution(in.judged, material);
  const auto judged = porous_series(all);
  for (const Series* s : judged) f(*s, all, [&](const std::string& text) { return of(judged.size(), *s, text); });
}
}  // namespace

// Claim 1: every porous tissue keeps more area than the dense one.
void claim_porous_keeps_area(const CheckInput& in, const Item& it, Recorder& rec) {
  each_porous_series(in, it.material, [&](const Series& s, const std::vector<Series>&, const Subject& subject) {
    std::vector<Verdict> v;
    std::string m;
    if (s.dried() && !s.dense.empty())
      for (const auto* c : s.porous) {
        const Comparison cmp = exceeds(in.judged, in.twins, c, s.dense[0], s.x, area(), "A/A0");
        v.push_back(cmp.verdict);
        m += (m.empty() ? "" : "; ") + cmp.text;
      }
    rec.add("claim", claim_text(in.ref, 1), subject(it.material + " tissues " + s.at()), combine(v), m.empty() ? "-" : m,
            "every porous A/A0 > dense", kMarginText, "paper conclusion 1");
  });
}

// Claim 2: every pore shrinks (pore A/A0 below 1 beyond its scatter).
void claim_pores_shrink(const CheckInput& in, const Item& it, Recorder& rec) {
  each_porous_series(in, it.material, [&](const Series& s, const std::vector<Series>&, const Subject& subject) {
    std::vector<Verdict> v;
    std::string m;
    if (s.dried())
      for (const auto* c : s.porous) {
        const double val = value_at(c, s.x, pore);
        const Margin mg = noise_margin(scatter_of(c, s.x, "pore A/A0"), NAN, resolution_spread(in.judged, c, s.x, pore),
                                       step_spread(in.twins, c, nullptr, s.x, pore));
        v.push_back(judge(1.0 - val, mg));
        m += (m.empty() ? "" : "; ") + c->variant + " " + fmt(val, 4) + " (" + margin_text(mg) + ")";
      }
    rec.add("claim", claim_text(in.ref, 2), subject(it.material + " porous tissues " + s.at()), combine(v), m.empty() ? "-" : m,
            "pore A/A0 < 1", kMarginText, "paper conclusion 2");
  });
}

// Claim 3: pores of the most porous tissue shrink less than those of the least.
void claim_pores_of_porous_shrink_less(const CheckInput& in, const Item& it, Recorder& rec) {
  each_porous_series(in, it.material, [&](const Series& s, const std::vector<Series>&, const Subject& subject) {
    const bool app = s.dried() && s.lo && s.hi && s.lo != s.hi;
    const Comparison cmp =
        app ? exceeds(in.judged, in.twins, s.hi, s.lo, s.x, pore, "pore A/A0") : Comparison{Verdict::NotApplicable, "-", "-"};
    rec.add("claim", claim_text(in.ref, 3), subject(it.material + " " + s.at()), cmp.verdict, cmp.text,
            "pore A/A0 higher at higher porosity", kMarginText, "paper conclusion 3");
  });
}

// Claim 5: porosity falls, fastest in the least porous tissue. Porosity is
// one number a tissue; its scatter is taken as the pore-area scatter
// relative to the mean pore area.
void claim_porosity_falls(const CheckInput& in, const Item& it, Recorder& rec) {
  each_porous_series(in, it.material, [&](const Series& s, const std::vector<Series>&, const Subject& subject) {
    const double x = s.x;
    std::vector<Verdict> v;
    std::string m;
    auto por_scatter = [&](const CaseRun* c) {
      const double mean = value_at(c, x, pore);
      return value_at(c, x, por) * scatter_of(c, x, "pore A/A0") / mean;
    };
    if (s.dried() && s.lo && s.hi && s.lo != s.hi) {
      for (const auto* c : s.porous) {
        const Margin mg = noise_margin(por_scatter(c), NAN, resolution_spread(in.judged, c, x, por),
                                       step_spread(in.twins, c, nullptr, x, por));
        v.push_back(judge(1.0 - value_at(c, x, por), mg));
        m += (m.empty() ? "" : "; ") + c->variant + " " + fmt(value_at(c, x, por), 4) + " (" + margin_text(mg) + ")";
      }
      const Margin mg =
          noise_margin(por_scatter(s.lo), por_scatter(s.hi), difference_spread(in.judged, s.hi, s.lo, x, por),
                       step_spread(in.twins, s.hi, s.lo, x, por));
      const double d = value_at(s.hi, x, por) - value_at(s.lo, x, por);
      v.push_back(judge(d, mg));
      m += "; " + s.hi->variant + " - " + s.lo->variant + " " + fmt(d, 2) + " (" + margin_text(mg) + ")";
    }
    rec.add("claim", claim_text(in.ref, 5), subject(it.material + " " + s.at()), combine(v), m.empty() ? "-" : m,
            "porosity/porosity0 < 1, lowest for the least porous", kMarginText, "paper conclusion 5");
  });
}

// Claim 7: the perimeter hardly depends on porosity (spread below 2 points).
void claim_perimeter_independent(const CheckInput& in, const Item& it, Recorder& rec) {
  const Metric& P = metrics().at("P/P0");
  // P/P0's spread over a series' tissues at state x (NaN below two values).
  auto spread_of = [&](const Series& o, double x) {
    double pmin = 1e9, pmax = -1e9;
    int n = 0;
    for (const auto* c : o.both)
      if (const double v = value_at(c, x, P); std::isfinite(v)) pmin = std::min(pmin, v), pmax = std::max(pmax, v), ++n;
    return n >= 2 ? pmax - pmin : NAN;
  };
  each_porous_series(in, it.material, [&](const Series& s, const std::vector<Series>& all, const Subject& subject) {
    double pmin = 1e9, pmax = -1e9, worst_scatter = NAN, step = NAN;  // NaN: not measured
    for (const auto* c : s.both) {
      const double v = value_at(c, s.x, P);
      if (std::isfinite(v)) pmin = std::min(pmin, v), pmax = std::max(pmax, v);
      const double sc = scatter_of(c, s.x, "P/P0");
      if (std::isfinite(sc)) worst_scatter = std::fmax(worst_scatter, sc);
      step = std::fmax(step, step_spread(in.twins, c, nullptr, s.x, P));  // a tissue's own move with the step
    }
    const bool app = s.both.size() >= 2 && s.dried() && pmax >= pmin;
    const Margin mg = noise_margin(worst_scatter, worst_scatter, app ? series_spread(all, s, spread_of) : NAN, step);
    const double spread = pmax - pmin;
    rec.add("claim", claim_text(in.ref, 7), subject(it.material + " tissues " + s.at()),
            app ? judge(in.cfg.perimeter_spread - spread, mg) : Verdict::NotApplicable,
            app ? "P/P0 spread " + fmt(spread) + " (" + fmt(pmin) + " to " + fmt(pmax) + "; " + margin_text(mg) + ")"
                : "-",
            "spread across porosities below " + fmt(in.cfg.perimeter_spread), kMarginText,
            "'hardly affected': 2 points, small against the ~15 % perimeter drop expected at X/X0=0.3",
            app ? spread : NAN);
  });
}

// Claim 4: grape shrinks more than apple, case design by case design.
void claim_grape_shrinks_more(const CheckInput& in, const Item&, Recorder& rec) {
  std::vector<Verdict> v;
  std::string m;
  for (const auto& g : in.judged) {
    if (g.material != "grape") continue;
    for (const auto& a : in.judged) {
      if (a.material != "apple" || !same_design(a, g) || !same_resolution(a, g)) continue;
      const double x = lowest_common({&a, &g});
      if (!(x > 0 && x < 1)) continue;
      const Comparison cmp = exceeds(in.judged, in.twins, &a, &g, x, area(), "A/A0");
      v.push_back(cmp.verdict);
      m += (m.empty() ? "" : "; ") + g.scene.substr(0, 6) + " " + g.variant + " @" + fmt(x) + ": apple " +
           fmt(value_at(&a, x, area()), 4) + " grape " + fmt(value_at(&g, x, area()), 4) + " (" + cmp.margin_text + ": " +
           cmp.verdict.text() + ")";
    }
  }
  rec.add("claim", claim_text(in.ref, 4), "grape vs apple, same case, lowest common state", combine(v),
          m.empty() ? "-" : m, "grape A/A0 < apple A/A0", kMarginText, "paper conclusion 4 (higher a/b in grape)");
}

// Claim 6: apple dense tissue directions, each change against its cell scatter.
void claim_apple_directions(const CheckInput& in, const Item&, Recorder& rec) {
  const std::vector<std::pair<std::string, double>> want = {{"A/A0", -1}, {"D/D0", -1}, {"P/P0", -1},
                                                            {"R/R0", -1}, {"C/C0", -1}, {"EL/EL0", +1}};
  const auto all = series_by_resolution(in.judged, "apple");
  for (const Series& s : all) {
    std::vector<Verdict> v;
    std::string m;
    if (!s.dense.empty()) {
      const CaseRun& d = *s.dense[0];
      const StateRow *first = nullptr, *last = nullptr;  // change_over's interval
      for (const auto& st : d.states)
        if (st.equilibrium) last = &st, first = first ? first : &st;
      for (const auto& [q, sign] : want) {
        const Metric& metric = metrics().at(q);
        const double ch = change_over(d, metric, 0, false);
        const double sc = last ? scatter_of(&d, last->x_nominal, q) : NAN;
        // The same change to the same state at the other resolutions.
        double res = NAN;  // not measured until another resolution gives it
        if (last)
          for (const Series& o : all)
            if (&o != &s && !o.dense.empty()) {
              const double och =
                  value_at(o.dense[0], last->x_nominal, metric) - value_at(o.dense[0], first->x_nominal, metric);
              if (std::isfinite(och) && std::isfinite(ch)) res = std::fmax(res, std::abs(ch - och));
            }
        // With the step alone (the fresh state is every ratio's 1: the end value's move is the change's).
        const double step = last ? step_spread(in.twins, &d, nullptr, last->x_nominal, metric) : NAN;
        const Margin mg = noise_margin(sc, NAN, res, step);
        const Verdict vq = judge(sign * ch, mg);
        v.push_back(vq);
        m += (m.empty() ? "" : "; ") + q + " " + fmt(ch, 2) + " (" + margin_text(mg) + ": " + vq.text() + ")";
      }
    }
    rec.add("claim", claim_text(in.ref, 6), of(all.size(), s, "apple dense tissue"), combine(v), m.empty() ? "-" : m,
            "A D P R C decrease, EL increases",
            "change beyond the largest of 2 x standard error over cells at the last state, the same change's move "
            "with resolution and its move with the step (step twin)",
            "paper section 4.1");
  }
}

}  // namespace drycell::validation::units
