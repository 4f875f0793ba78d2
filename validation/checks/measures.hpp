#pragma once
// What the check units share: number formatting as checks.csv writes it, the
// metrics by name, and the claims' noise margins on a set of cases.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "unit.hpp"

namespace drycell::validation::measures {

std::string fmt(double v, int prec = 3);

using Metric = std::function<double(const StateRow&)>;
// Normalised metrics by their literature name ("A/A0", ..., "total porosity").
const std::map<std::string, Metric>& metrics();

// Lowest nominal state every listed case reached in equilibrium (-1: none).
double lowest_common(const std::vector<const CaseRun*>& cs);
// Change of a metric over drying: value at the lowest equilibrium state at or
// above x_min minus at X = 1 (final_stage: minus the state before it).
double change_over(const CaseRun& c, const Metric& m, double x_min, bool final_stage);
// Standard error of the mean over the finite entries (NaN below two).
double standard_error(const std::vector<double>& v);
// The scatter behind a tissue mean at state x: per cell for the cell
// metrics, per pore for "pore A/A0".
double scatter_of(const CaseRun* c, double x, const std::string& metric);
// How far the metric at state x moves between this case and the same design
// at another resolution among `runs`: noise a claim on the value must exceed.
// Every spread below is NaN where it has nothing to compare (not measured:
// noise_margin tells that from a measured 0).
double resolution_spread(const std::vector<CaseRun>& runs, const CaseRun* c, double x, const Metric& m);
// The same for a difference a - b of two cases at one resolution: how far
// m(a) - m(b) at state x moves when both designs are taken at another
// resolution among `runs` (a shift both sides share is not noise on the
// difference); where another resolution has one side only, that side's
// move (resolution_spread); NaN where there is no other resolution.
double difference_spread(const std::vector<CaseRun>& runs, const CaseRun* a, const CaseRun* b, double x,
                         const Metric& m);
// How far the metric at state x moves with the step alone: |m(c) - m(twin)|
// for C's step twin among TWINS, or with B, how far the difference
// m(c) - m(b) moves when both are taken at the twins' step (one side's
// twin only: that side's move). NaN where there is no twin (or it did not
// reach x in equilibrium).
double step_spread(const std::vector<CaseRun>& twins, const CaseRun* c, const CaseRun* b, double x, const Metric& m);
// The metric at nominal state x if the case reached it in equilibrium, else NaN.
double value_at(const CaseRun* c, double x, const Metric& m);

// The claim's text from reference_data/paper_claims.csv.
std::string claim_text(const Reference& ref, int id);
extern const char* const kMarginText;

// "a exceeds b" in one metric beyond the noise margin, as verdict and text.
struct Comparison {
  Verdict verdict;
  std::string text;
  std::string margin_text;  // margin_text() of its margin
};
// "margin 0.0035", or "no noise measured" (judge() then gives INCONCLUSIVE).
std::string margin_text(const Margin& m);
Comparison exceeds(const std::vector<CaseRun>& runs, const std::vector<CaseRun>& twins, const CaseRun* a,
                   const CaseRun* b, double x, const Metric& m, const std::string& name);

// A material's porosity series among the judged cases at one resolution,
// compared at the lowest state all of them reached.
struct Series {
  std::vector<const CaseRun*> dense, porous, both;
  const CaseRun *lo = nullptr, *hi = nullptr;  // least and most porous
  double x = -1;
  std::string resolution;  // resolution_label of its cases
  bool dried() const { return x > 0 && x < 1; }
  // x < 0: no state the series shares (no tissue of that kind ran).
  std::string at() const { return x < 0 ? "(no common dried state)" : "at X/X0=" + fmt(x); }
};
// One series per resolution the material's tissues were run at, in the order
// of the cases (one, empty of cases, if none ran): a claim never compares a
// porous tissue at one resolution with a dense one at another.
std::vector<Series> series_by_resolution(const std::vector<CaseRun>& runs, const std::string& material);
// How much a series quantity q(series, x) at this series' state moves in the
// other series (other resolutions): the largest |q(s) - q(o)| where both are
// finite, 0 if none.
double series_spread(const std::vector<Series>& all, const Series& s,
                     const std::function<double(const Series&, double)>& q);

}  // namespace drycell::validation::measures
