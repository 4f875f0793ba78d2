// The model against the literature (reference_data/): stated directions,
// fresh cell shapes, end points, digitised curves. One unit per group; each
// judges the cases of the profile's reading.
#include <cmath>
#include <cstdlib>

#include "case_set.hpp"
#include "measures.hpp"

namespace drycell::validation::units {
using measures::fmt;
using measures::Metric;

// A stated direction of change over drying, per material and scene
// (porosity: the porous tissues of the series).
void trend(const CheckInput& in, const Item& it, Recorder& rec) {
  const RefTrend& t = *it.trend;
  const auto mit = measures::metrics().find(t.quantity);
  if (mit == measures::metrics().end()) return;
  const bool porosity = t.quantity == "total porosity";
  const bool final_stage = t.x_range.find("final") != std::string::npos;
  double x_min = 0;
  if (t.x_range.find("-") != std::string::npos && t.x_range.find("whole") == std::string::npos)
    x_min = std::strtod(t.x_range.substr(t.x_range.find('-') + 1).c_str(), nullptr);
  for (const std::string scene : {"tissue", "single_cell"}) {
    if (porosity && scene == "single_cell") continue;
    const auto cs = porosity ? select(in.judged, {t.material, scene, Porosity::Porous, true})
                             : select(in.judged, {t.material, scene});
    if (cs.empty()) continue;
    std::string measured;
    bool all = true, applicable = false;
    for (const auto* c : cs) {
      const double ch = measures::change_over(*c, mit->second, x_min, final_stage);
      const std::string d = direction(ch, in.cfg.flat);
      if (d == "unknown") continue;
      applicable = true;
      all = all && direction_matches(t.direction, d);
      measured += (measured.empty() ? "" : "; ") + c->variant + " " + fmt(ch, 2) + " " + d;
    }
    rec.add("trend", t.quantity + " direction against " + t.source, t.material + " " + scene,
            pass_fail(applicable, all), measured.empty() ? "no equilibrium states" : measured,
            t.direction + " (" + t.x_range + ")",
            "change over " + std::string(final_stage ? "last step" : "range") + "; abs(change) <= " + fmt(in.cfg.flat) +
                " is constant",
            porosity ? "open pores only: the paper itself predicts porosity falls where experiments see it rise"
                     : "direction stated in the source's abstract");
  }
}

// A fresh absolute value (X/X0 = 1) against the fresh model cells (mean over cells).
void fresh_shape(const CheckInput& in, const Item& it, Recorder& rec) {
  const RefPoint& p = *it.point;
  if (p.x < 1.0) return;
  static const std::map<std::string, Metric> abs_metric = {
      {"A_um2", [](const StateRow& r) { return r.mean_A_um2; }}, {"D_um", [](const StateRow& r) { return r.mean_D_um; }},
      {"P_um", [](const StateRow& r) { return r.mean_P_um; }},   {"R", [](const StateRow& r) { return r.mean_R; }},
      {"EL", [](const StateRow& r) { return r.mean_EL; }},       {"C", [](const StateRow& r) { return r.mean_C; }}};
  const auto am = abs_metric.find(p.quantity);
  if (am == abs_metric.end()) return;
  for (const std::string scene : {"tissue", "single_cell"}) {
    std::string measured;
    bool ok = true, app = false;
    for (const auto* c : select(in.judged, {p.material, scene})) {
      const StateRow* f = c->at(1.0);
      if (!f || !f->equilibrium || f->cell_consistency.empty()) continue;
      app = true;
      const double v = am->second(*f);
      ok = ok && std::abs(v - p.value) <= in.cfg.shape_band * std::abs(p.value);
      measured += (measured.empty() ? "" : "; ") + c->variant + " " + fmt(v, 3);
      if (scene == "single_cell") break;  // every single-cell case has the same fresh state
    }
    rec.add("fresh_shape", p.quantity + " of the fresh cell against " + p.source, p.material + " " + scene,
            pass_fail(app, ok), measured.empty() ? "no fresh state" : measured, fmt(p.value) + " (" + p.kind + ")",
            "+-" + fmt(in.cfg.shape_band * 100) + " %",
            "stated without uncertainty; a 10 % band flags only differences a reader would call large. The model's cells start as regular hexagons");
  }
}

// A dried end point on the measured-X/X0 curve, interpolated or extrapolated.
void endpoint(const CheckInput& in, const Item& it, Recorder& rec) {
  const RefPoint& p = *it.point;
  if (p.x >= 1.0) return;
  const auto mit = measures::metrics().find(p.quantity);
  if (mit == measures::metrics().end()) return;
  for (const std::string scene : {"tissue", "single_cell"}) {
    const auto cs = select(in.judged, {p.material, scene});
    if (cs.empty()) continue;
    std::string measured;
    std::vector<Verdict> verdicts;
    bool extrapolated = false;
    for (const auto* c : cs) {
      const EndpointValue e = value_at_moisture(*c, mit->second, p.x);
      if (e.too_far)
        measured += (measured.empty() ? "" : "; ") + c->variant + " ends at X/X0 " + fmt(e.from_x, 3) +
                    ": too far to extrapolate";
      if (!std::isfinite(e.value)) continue;
      extrapolated = extrapolated || e.extrapolated;
      verdicts.push_back(std::abs(e.value - p.value) <= in.cfg.endpoint_band ? Verdict::Pass : Verdict::Fail);
      measured += (measured.empty() ? "" : "; ") + c->variant + " " + fmt(e.value, 3) +
                  (e.extrapolated ? " (extrapolated from X/X0 " + fmt(e.from_x, 3) + ")" : "");
      // Extrapolated past the moisture the model could no longer hold (D32):
      // the reader is told the model's own answer there.
      for (const auto& s : c->states)
        if (e.extrapolated && s.stop_reason == "physical_limit" && p.x < s.x_measured)
          measured += " [beyond the model's physical limit at measured X/X0 " + fmt(s.x_measured, 3) + "]";
    }
    rec.add("endpoint", p.quantity + " at X/X0=" + fmt(p.x) + " against " + p.source, p.material + " " + scene,
            combine(verdicts), measured.empty() ? "no equilibrium states" : measured, fmt(p.value) + " (" + p.kind + ")",
            "+-" + fmt(in.cfg.endpoint_band),
            extrapolated ? "EXTRAPOLATED: the sweep ends above X/X0=" + fmt(p.x) +
                               "; linear in measured X/X0 through its last two equilibrium states, "
                               "never further than the sweep's own span"
                         : "interpolated linearly in measured X/X0; stated as 'about': +-" + fmt(in.cfg.endpoint_band));
  }
}

// RMS against each digitised curve (reference_data/curves), per tissue case.
void curve(const CheckInput& in, const Item&, Recorder& rec) {
  if (in.ref.curves.empty())
    rec.add("curve", "RMS against digitised literature curves", "all", Verdict::NotApplicable, "-", "-", "-",
            "no digitised curve in reference_data/curves: end points and directions are used instead");
  for (const auto& cv : in.ref.curves) {
    const auto mit = measures::metrics().find(cv.quantity);
    if (mit == measures::metrics().end()) continue;
    for (const auto* c : select(in.judged, {cv.material, "tissue"})) {
      double ss = 0, band = 0;
      int n = 0;
      for (const auto& s : c->states) {
        const double v = cv.at(s.x_measured);  // the moisture the cells hold, not their label
        if (!s.equilibrium || !std::isfinite(v)) continue;
        ss += std::pow(mit->second(s) - v, 2);
        ++n;
      }
      for (double bd : cv.band)
        if (std::isfinite(bd)) band = std::max(band, bd);
      const double tol = band > 0 ? band : 0.05;
      const double rms = n ? std::sqrt(ss / n) : NAN;
      rec.add("curve", cv.quantity + " RMS against " + cv.source + " " + cv.figure, c->name, pass_fail(n > 0, rms <= tol),
              "RMS " + fmt(rms) + " over " + std::to_string(n) + " states", "curve " + cv.file, fmt(tol),
              band > 0 ? "the curve's own band" : "no band given: 0.05 allowed", rms);
    }
  }
}

}  // namespace drycell::validation::units
