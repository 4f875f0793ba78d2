#include "measures.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "case_set.hpp"
#include "validation/step_twins.hpp"

namespace drycell::validation::measures {

std::string fmt(double v, int prec) {
  if (!std::isfinite(v)) return "nan";
  std::ostringstream o;
  o.precision(prec);
  o << v;
  return o.str();
}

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

double change_over(const CaseRun& c, const Metric& m, double x_min, bool final_stage) {
  std::vector<const StateRow*> rows;
  for (const auto& s : c.states)
    if (s.equilibrium && s.x_nominal >= x_min - 1e-9) rows.push_back(&s);
  if (rows.size() < 2) return NAN;
  if (final_stage) return m(*rows.back()) - m(*rows[rows.size() - 2]);
  return m(*rows.back()) - m(*rows.front());
}

double standard_error(const std::vector<double>& v) {
  double s = 0, s2 = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x, s2 += x * x, ++n;
  if (n < 2) return NAN;
  const double mean = s / n, var = std::max(0.0, (s2 - n * mean * mean) / (n - 1));
  return std::sqrt(var / n);
}

// NaN where there is one sample only (a single cell): not measured, so only
// the resolution or step term can give a margin.
double scatter_of(const CaseRun* c, double x, const std::string& metric) {
  const StateRow* r = c->at(x);
  if (!r) return NAN;
  if (metric == "pore A/A0") return standard_error(r->pore_A_norm_each);
  const auto it = r->cell_norm.find(metric);
  return it == r->cell_norm.end() ? NAN : standard_error(it->second);
}

double resolution_spread(const std::vector<CaseRun>& runs, const CaseRun* c, double x, const Metric& m) {
  const StateRow* r = c->at(x);
  if (!r || !r->equilibrium) return NAN;
  double spread = NAN;
  for (const auto& o : runs)
    if (&o != c && o.material == c->material && same_design(o, *c) && !same_resolution(o, *c))
      if (const StateRow* q = o.at(x); q && q->equilibrium) spread = std::fmax(spread, std::abs(m(*q) - m(*r)));
  return spread;
}

double difference_spread(const std::vector<CaseRun>& runs, const CaseRun* a, const CaseRun* b, double x,
                         const Metric& m) {
  const double d = value_at(a, x, m) - value_at(b, x, m);
  if (!std::isfinite(d)) return NAN;
  double spread = NAN;
  bool paired = false;
  for (const auto& a2 : runs) {
    if (a2.material != a->material || !same_design(a2, *a) || same_resolution(a2, *a)) continue;
    for (const auto& b2 : runs) {
      if (b2.material != b->material || !same_design(b2, *b) || !same_resolution(b2, a2) || &b2 == &a2) continue;
      const double d2 = value_at(&a2, x, m) - value_at(&b2, x, m);
      if (std::isfinite(d2)) spread = std::fmax(spread, std::abs(d - d2)), paired = true;
    }
  }
  // One side only ran at another resolution: its own move is the one known
  // (the other side may share it or not).
  if (!paired) spread = std::fmax(resolution_spread(runs, a, x, m), resolution_spread(runs, b, x, m));
  return spread;
}

double step_spread(const std::vector<CaseRun>& twins, const CaseRun* c, const CaseRun* b, double x, const Metric& m) {
  const CaseRun *tc = step_twin(twins, c), *tb = step_twin(twins, b);
  auto moved = [&](const CaseRun* run, const CaseRun* twin) {  // NaN: not measured
    return twin ? std::abs(value_at(twin, x, m) - value_at(run, x, m)) : NAN;
  };
  if (!b) return moved(c, tc);
  if (tc && tb) {
    const double d = value_at(c, x, m) - value_at(b, x, m), d2 = value_at(tc, x, m) - value_at(tb, x, m);
    if (std::isfinite(d) && std::isfinite(d2)) return std::abs(d2 - d);
  }
  return std::fmax(moved(c, tc), moved(b, tb));
}

double value_at(const CaseRun* c, double x, const Metric& m) {
  const StateRow* r = c->at(x);
  return r && r->equilibrium ? m(*r) : NAN;
}

std::string claim_text(const Reference& ref, int id) {
  for (const auto& [k, t] : ref.claims)
    if (k == id) return t;
  return std::string("claim ") + std::to_string(id);
}

const char* const kMarginText =
    "difference beyond the largest of 2 x combined standard error over cells (pores), the same "
    "difference's change with resolution and its change with the step (step twins); else INCONCLUSIVE";

std::string margin_text(const Margin& m) { return m.measured ? "margin " + fmt(m.value, 2) : "no noise measured"; }

Comparison exceeds(const std::vector<CaseRun>& runs, const std::vector<CaseRun>& twins, const CaseRun* a,
                   const CaseRun* b, double x, const Metric& m, const std::string& name) {
  Comparison cmp;
  const double va = value_at(a, x, m), vb = value_at(b, x, m);
  const double res = difference_spread(runs, a, b, x, m);
  const Margin mg = noise_margin(scatter_of(a, x, name), scatter_of(b, x, name), res, step_spread(twins, a, b, x, m));
  cmp.verdict = judge(va - vb, mg);
  cmp.margin_text = margin_text(mg);
  cmp.text = a->variant + " " + fmt(va, 4) + " vs " + b->variant + " " + fmt(vb, 4) + " (" + cmp.margin_text + ": " +
             cmp.verdict.text() + ")";
  return cmp;
}

namespace {
Series series_at(const std::vector<CaseRun>& runs, const std::string& material, const CaseRun* resolution_of) {
  Series s;
  s.dense = select(runs, {material, "tissue", Porosity::Dense, true, resolution_of});
  s.porous = select(runs, {material, "tissue", Porosity::Porous, true, resolution_of});
  s.both = s.dense;
  s.both.insert(s.both.end(), s.porous.begin(), s.porous.end());
  s.x = lowest_common(s.both);
  for (const auto* c : s.porous) {
    if (!s.lo || porosity_rank(*c) < porosity_rank(*s.lo)) s.lo = c;
    if (!s.hi || porosity_rank(*c) > porosity_rank(*s.hi)) s.hi = c;
  }
  if (resolution_of) s.resolution = resolution_label(*resolution_of);
  return s;
}
}  // namespace

std::vector<Series> series_by_resolution(const std::vector<CaseRun>& runs, const std::string& material) {
  std::vector<Series> out;
  std::vector<const CaseRun*> seen;
  for (const auto& r : runs) {
    if (r.material != material || r.scene != "tissue") continue;
    if (std::any_of(seen.begin(), seen.end(), [&](const CaseRun* o) { return same_resolution(*o, r); })) continue;
    seen.push_back(&r);
    Series s = series_at(runs, material, &r);
    if (!s.both.empty()) out.push_back(std::move(s));
  }
  if (out.empty()) out.push_back(series_at(runs, material, nullptr));
  return out;
}

double series_spread(const std::vector<Series>& all, const Series& s,
                     const std::function<double(const Series&, double)>& q) {
  const double v = q(s, s.x);
  if (!std::isfinite(v)) return NAN;
  double spread = NAN;
  for (const auto& o : all)
    if (&o != &s)
      if (const double w = q(o, s.x); std::isfinite(w)) spread = std::fmax(spread, std::abs(v - w));
  return spread;
}

}  // namespace drycell::validation::measures
