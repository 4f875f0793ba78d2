// The list of check units and the loop that runs them. Adding a check or a
// claim: its function in the file of its kind (health, literature, claims),
// declared in unit.hpp, and one line here, in report order within its scope.
#include "unit.hpp"

namespace drycell::validation {

const std::vector<CheckUnit>& check_units() {
  using namespace units;
  static const std::vector<CheckUnit> list = {
      {"consistency", Scope::Case, consistency},
      {"fluid_order", Scope::Case, fluid_order},
      {"equilibrium", Scope::Case, equilibrium},
      {"containment", Scope::Case, containment},
      {"mass_balance", Scope::Case, mass_balance},
      {"moisture", Scope::Case, moisture},
      {"trend", Scope::Trend, trend},
      {"fresh_shape", Scope::Point, fresh_shape},
      {"endpoint", Scope::Point, endpoint},
      {"curve", Scope::Literature, curve},
      {"claim 1", Scope::Material, claim_porous_keeps_area},
      {"claim 2", Scope::Material, claim_pores_shrink},
      {"claim 3", Scope::Material, claim_pores_of_porous_shrink_less},
      {"claim 5", Scope::Material, claim_porosity_falls},
      {"claim 7", Scope::Material, claim_perimeter_independent},
      {"claim 4", Scope::Claims, claim_grape_shrinks_more},
      {"claim 6", Scope::Claims, claim_apple_directions},
  };
  return list;
}

void Recorder::add(const std::string& group, const std::string& check, const std::string& subject, Verdict verdict,
                   const std::string& measured, const std::string& expected, const std::string& tol,
                   const std::string& reason, double value) {
  CheckResult r;
  r.group = group + suffix_;
  r.id = r.group + "-" + std::to_string(++n_);
  r.check = check;
  r.subject = subject;
  r.verdict = verdict;
  r.measured = measured;
  r.expected = expected;
  r.tolerance = tol;
  r.reason = reason;
  r.required = cfg_.required.count(r.group) > 0;
  r.case_name = case_;
  r.value = value;
  out_.push_back(std::move(r));
}

namespace {

void run_scope(Scope scope, const CheckInput& in, const Item& item, Recorder& rec) {
  for (const auto& u : check_units())
    if (u.scope == scope) u.run(in, item, rec);
}

}  // namespace

std::vector<CheckResult> run_checks(const std::vector<CaseRun>& all_runs, const Reference& ref, const CheckConfig& cfg) {
  std::vector<CheckResult> out;
  Recorder rec(out, cfg);
  // Literature and the paper's claims are judged on the profile's reading only.
  // A step twin is a noise measure of its case, not one more case to compare.
  std::vector<CaseRun> judged, twins;
  for (const auto& c : all_runs)
    if (c.reading == cfg.judged_reading) (c.step_twin_of.empty() ? judged : twins).push_back(c);
  const CheckInput in{all_runs, judged, twins, ref, cfg};

  // Cases of the other drying reading run beside the judged ones for the
  // report's side-by-side comparison: their health is reported in groups of
  // their own ("<group>_other_reading"), findings that do not fail the
  // profile, so a profile is judged on the reading it names.
  for (const auto& c : all_runs) {
    rec.set_group_suffix(c.reading != cfg.judged_reading ? "_other_reading" : "");
    // A twin's rows say whose twin it is: the report's tables list only the cases.
    rec.set_case(c.step_twin_of.empty() ? c.name : c.name + " (step twin of " + c.step_twin_of + ")");
    Item item;
    item.run = &c;
    run_scope(Scope::Case, in, item, rec);
  }
  rec.set_group_suffix("");
  rec.set_case("");
  for (const auto& t : ref.trends) {
    Item item;
    item.trend = &t;
    run_scope(Scope::Trend, in, item, rec);
  }
  for (const auto& p : ref.points) {
    Item item;
    item.point = &p;
    run_scope(Scope::Point, in, item, rec);
  }
  run_scope(Scope::Literature, in, Item{}, rec);
  for (const std::string mat : {"apple", "grape"}) {  // the paper's two materials, always reported
    Item item;
    item.material = mat;
    run_scope(Scope::Material, in, item, rec);
  }
  run_scope(Scope::Claims, in, Item{}, rec);
  return out;
}

const std::vector<std::string>& check_groups() {
  // Every group a unit records (test Profile.CheckGroupsNameEveryGroupTheChecksRecord).
  static const std::vector<std::string> groups = {
      "consistency", "fluid_order", "equilibrium", "containment", "mass_balance", "moisture", "moisture_turgor",
      "trend",       "fresh_shape", "endpoint",    "curve",       "claim"};
  return groups;
}

}  // namespace drycell::validation
