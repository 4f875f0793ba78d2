// The numerical health of each case: one unit per group, each judging the
// case it is given (Scope::Case).
#include <algorithm>
#include <cmath>

#include "measures.hpp"

namespace drycell::validation::units {
using measures::fmt;

namespace {
// A state's pooled spread of e_i over its interior particles (cells with two
// or more): the sampling error a cell with a single interior particle has.
double pooled_sd(const StateRow& s) {
  double ss = 0;
  long dof = 0;
  for (size_t k = 0; k < s.cell_consistency_se.size() && k < s.cell_n_interior.size(); ++k) {
    const int n = s.cell_n_interior[k];
    if (n < 2 || !std::isfinite(s.cell_consistency_se[k])) continue;
    const double sd = s.cell_consistency_se[k] * std::sqrt(n);
    ss += sd * sd * (n - 1), dof += n - 1;
  }
  return dof > 0 ? std::sqrt(ss / dof) : NAN;
}
}  // namespace

// A cell's error is the mean of e_i over its interior particles; at quick
// resolution a dried cell has a handful of them (the paper's +-3 % was stated
// at 656 fluid particles a cell), so each cell mean carries its sampling error
// se = sd(e_i)/sqrt(n). A cell fails when even |e| - 2 se exceeds the bound,
// passes when |e| + 2 se stays within it, and is undecided otherwise: a claim
// decided within the run's own noise is INCONCLUSIVE. Run folders that record
// no spread (before 2026-12-23) are judged on the means alone, as before.
void consistency(const CheckInput& in, const Item& it, Recorder& rec) {
  const CaseRun& c = *it.run;
  const double tol = in.cfg.consistency_tol;
  double worst = 0, worst_se = NAN, fail_excess = -INFINITY, fail_value = 0, fail_se = NAN;
  std::string where = "-", fail_where, unmeasured;
  int n = 0, undecided = 0, unjudged = 0;
  bool sampled = false;
  std::string limit;
  for (const auto& s : c.states) {
    // A state stopped at the physical limit (D32) never reached its
    // equilibrium: its fluid is not a result to judge (the equilibrium check
    // names the limit).
    if (s.stop_reason == "physical_limit") {
      limit = "; X/X0=" + fmt(s.x_nominal) + " stopped at the physical limit, not judged";
      continue;
    }
    const bool has_se = s.cell_consistency_se.size() == s.cell_consistency.size();
    sampled = sampled || has_se;
    const double pooled = has_se ? pooled_sd(s) : NAN;
    int missing = 0;
    for (size_t k = 0; k < s.cell_consistency.size(); ++k) {
      const double e = s.cell_consistency[k];
      if (!std::isfinite(e)) {
        ++missing;
        continue;
      }
      ++n;
      const std::string here = "X/X0=" + fmt(s.x_nominal) + " cell " + std::to_string(k);
      double se = 0;
      if (has_se) {
        se = s.cell_consistency_se[k];
        if (!std::isfinite(se)) se = pooled;  // a single interior particle
      }
      if (std::abs(e) > std::abs(worst)) worst = e, worst_se = se, where = here;
      if (!std::isfinite(se)) {
        ++unjudged;  // no spread to judge a single particle by
        continue;
      }
      const double excess = std::abs(e) - 2 * se - tol;
      if (excess > 0 && excess > fail_excess) fail_excess = excess, fail_value = e, fail_se = se, fail_where = here;
      if (excess <= 0 && std::abs(e) + 2 * se > tol) ++undecided;
    }
    // A dried cell with too little fluid has no particle whose kernel support
    // lies inside its wall: the stated measure says nothing there, so the
    // check cannot vouch for that state (the all-particle figure is shown).
    if (missing > 0)
      unmeasured += "; X/X0=" + fmt(s.x_nominal) + ": " + std::to_string(missing) + " of " +
                    std::to_string(s.cell_consistency.size()) + " cells without a full-support particle (all-particle " +
                    fmt(s.consistency_all) + ")";
  }
  const bool failed = std::isfinite(fail_excess);
  const Verdict v = n == 0 && unmeasured.empty() ? Verdict::NotApplicable
                    : failed                     ? Verdict::Fail
                    : undecided + unjudged > 0 || !unmeasured.empty() ? Verdict::Inconclusive
                                                 : Verdict::Pass;
  auto with_se = [](double e, double se) {
    return fmt(e) + (std::isfinite(se) && se > 0 ? " +- " + fmt(se) + " (1 standard error)" : std::string());
  };
  std::string measured = n > 0 ? "worst " + with_se(worst, worst_se) + " (" + where + ")" : "no cell measurable";
  if (failed && sampled)
    measured = "beyond the bound by 2 standard errors: " + with_se(fail_value, fail_se) + " (" + fail_where + "); " + measured;
  if (undecided > 0)
    measured += "; " + std::to_string(undecided) + " cell-state(s) within 2 standard errors of the bound";
  if (unjudged > 0)
    measured += "; " + std::to_string(unjudged) + " cell-state(s) with one interior particle and no spread to judge it by";
  rec.add("consistency", "SPH zeroth-order consistency error per cell and state", c.name, v, measured + unmeasured + limit,
          "0", "+-" + fmt(tol),
          std::string("paper keeps it within +-3 %; measure: mean over fluid particles with full kernel support of sum V W - 1") +
              (sampled ? "; each cell mean judged with its sampling error (2 standard errors)" : ""),
          failed ? fail_value : worst);
}

// The consistency sum can look right while the fluid is in pairs (a
// diffusion bias cancelling the pairs' excess: docs/consistency.md), so the
// fluid's order is judged on its own.
void fluid_order(const CheckInput& in, const Item& it, Recorder& rec) {
  const CaseRun& c = *it.run;
  double worst = INFINITY;
  std::string where = "-", missing;
  for (const auto& s : c.states) {
    if (s.stop_reason == "physical_limit") continue;  // not a result (see consistency)
    for (size_t k = 0; k < s.cell_nearest_ratio.size(); ++k) {
      const std::string here = "X/X0=" + fmt(s.x_nominal) + " cell " + std::to_string(k);
      // Not a number: the cell had no fluid pair to measure, a broken state, never a pass.
      if (!std::isfinite(s.cell_nearest_ratio[k])) missing += (missing.empty() ? "" : ", ") + here;
      else if (s.cell_nearest_ratio[k] < worst) worst = s.cell_nearest_ratio[k], where = here;
    }
  }
  const Verdict v = !missing.empty() ? Verdict::Fail : pass_fail(std::isfinite(worst), worst >= in.cfg.nearest_ratio_min);
  rec.add("fluid_order", "fluid not clumped: nearest-neighbour distance over spacing, per cell and state", c.name, v,
          (missing.empty() ? "" : "not a number at " + missing + "; ") + "lowest " + fmt(worst) + " (" + where + ")",
          ">= " + fmt(in.cfg.nearest_ratio_min), "cell mean",
          "a regular fluid gives 0.8-0.9 and random points 0.5; pairs of particles count W(0) twice in every SPH sum",
          worst);
}

// A state the adaptive ramp stopped at the physical limit (D32: the wall no
// longer closes around less fluid) is the model's answer, not a numerical
// failure: it is named, and the states after it, which the sweep does not
// run, are not counted as missing. Any other stop fails.
void equilibrium(const CheckInput&, const Item& it, Recorder& rec) {
  const CaseRun& c = *it.run;
  std::string failed, limit;
  int reached = 0;
  for (const auto& s : c.states) {
    if (s.stop_reason == "physical_limit") {
      limit = "; X/X0=" + fmt(s.x_nominal) + ": physical limit at measured X/X0 " + fmt(s.x_measured, 3);
    } else if (!s.equilibrium) {
      failed += (failed.empty() ? "" : "; ") + ("X/X0=" + fmt(s.x_nominal) + " " + s.stop_reason);
    } else {
      ++reached;
    }
  }
  const int missing = limit.empty() ? c.expected_states - static_cast<int>(c.states.size()) : 0;
  if (missing > 0) failed += (failed.empty() ? "" : "; ") + std::to_string(missing) + " state(s) not run";
  rec.add("equilibrium", "turgor equilibrium reached at every state", c.name,
          pass_fail(true, failed.empty()),
          failed.empty() ? std::to_string(reached) + "/" + std::to_string(c.expected_states) + " states" + limit : failed,
          "all states", "criteria D12", "each state is quasi-static: metrics are only meaningful at equilibrium");
}

void containment(const CheckInput&, const Item& it, Recorder& rec) {
  const CaseRun& c = *it.run;
  std::string unstable;
  for (const auto& s : c.states)
    if (s.stop_reason == "unstable") unstable = "X/X0=" + fmt(s.x_nominal) + ": " + s.diagnostic;
  rec.add("containment", "no fluid crossed a wall; no cells interpenetrated; no NaN", c.name,
          pass_fail(true, unstable.empty()), unstable.empty() ? "no guard fired" : unstable, "none",
          "checked every check_interval steps",
          "the stability guard tests every fluid particle against its wall polygon and every wall particle against the other cells");
}

void mass_balance(const CheckInput& in, const Item& it, Recorder& rec) {
  const CaseRun& c = *it.run;
  double mb = 0;
  int judged = 0;
  std::string skipped;
  for (const auto& s : c.states) {
    // A state the guard stopped wrote no result (its row is NaN): containment
    // and equilibrium fail it; there is no balance to judge.
    if (s.stop_reason == "unstable") {
      skipped += "; X/X0=" + fmt(s.x_nominal) + " unstable: no result, judged by containment";
      continue;
    }
    ++judged;
    const double e = std::abs(s.mass_balance);
    if (!std::isfinite(e)) {  // std::max would pass over a NaN; it fails the check instead
      mb = e;
      break;
    }
    mb = std::max(mb, e);
  }
  rec.add("mass_balance", "fluid mass = start + integrated transfer", c.name,
          pass_fail(judged > 0, mb <= in.cfg.mass_balance_tol), "max abs error " + fmt(mb) + skipped, "0",
          fmt(in.cfg.mass_balance_tol),
          "the integrator adds exactly what it integrates: anything above round-off is lost or created mass", mb);
}

// The moisture the dried cells hold. Under prescribed moisture (the paper's
// protocol) it must be the nominal X/X0: every other verdict is read against
// it. Under the turgor-controlled reading it follows from the mechanics; the
// same comparison is a finding there (own group).
void moisture(const CheckInput& in, const Item& it, Recorder& rec) {
  const CaseRun& c = *it.run;
  double wm = 0;
  std::string at = "-";
  bool any = false;
  for (const auto& s : c.states) {
    if (s.x_nominal >= 1.0 || !s.equilibrium) continue;
    any = true;
    const double d = s.x_measured - s.x_nominal;
    if (std::abs(d) > std::abs(wm) || !std::isfinite(d))
      wm = d, at = "X/X0=" + fmt(s.x_nominal) + " measured " + fmt(s.x_measured, 4);
  }
  if (any && wm == 0) at = "every dried state exact";  // the adaptive ramp lands on X/X0 (D32)
  const bool prescribed = c.reading != "turgor_controlled";
  rec.add(prescribed ? "moisture" : "moisture_turgor", "measured X/X0 (fluid mass / fresh fluid mass) equals the nominal state",
          c.name, pass_fail(any, std::abs(wm) <= in.cfg.moisture_tol), "worst " + fmt(wm) + " (" + at + ")", "nominal",
          "+-" + fmt(in.cfg.moisture_tol),
          prescribed ? "the paper's moisture-content approach: a dried state holds the water of its X/X0"
                     : "turgor-controlled reading: the cell keeps the water the mechanics allows (a finding, not required)",
          wm);
}

}  // namespace drycell::validation::units
