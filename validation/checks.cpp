// The comparisons the check units share (the units: validation/checks/).
#include "checks.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

namespace drycell::validation {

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

Margin noise_margin(double scatter_a, double scatter_b, double resolution, double step) {
  Margin mg;
  const double a = std::isfinite(scatter_a) ? scatter_a : 0, b = std::isfinite(scatter_b) ? scatter_b : 0;
  mg.scatter = 2.0 * std::sqrt(a * a + b * b);
  mg.resolution = std::isfinite(resolution) ? resolution : 0;
  mg.step = std::isfinite(step) ? step : 0;
  mg.value = std::max({mg.scatter, mg.resolution, mg.step});
  mg.measured = std::isfinite(scatter_a) || std::isfinite(scatter_b) || std::isfinite(resolution) || std::isfinite(step);
  return mg;
}

Verdict judge(double excess, const Margin& m) {
  if (!std::isfinite(excess)) return Verdict::NotApplicable;
  // No noise measured at all (one sample, one resolution, no step twin): a
  // difference of any size is not shown to exceed the run's own noise.
  if (!m.measured || std::abs(excess) <= m.value) return Verdict::Inconclusive;
  return excess > 0 ? Verdict::Pass : Verdict::Fail;
}

Verdict combine(const std::vector<Verdict>& verdicts) {
  if (verdicts.empty()) return Verdict::NotApplicable;
  bool inc = false, na = false;
  for (const auto& v : verdicts) {
    if (v == Verdict::Fail) return Verdict::Fail;
    inc = inc || v == Verdict::Inconclusive;
    na = na || v == Verdict::NotApplicable;
  }
  return inc ? Verdict::Inconclusive : (na ? Verdict::NotApplicable : Verdict::Pass);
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

}  // namespace drycell::validation
