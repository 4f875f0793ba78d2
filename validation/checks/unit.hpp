#pragma once
// A check unit: one check group or paper claim. It is called once per item
// of its scope (a case, a literature trend or point, a material, or once),
// asks for the cases it needs by their metadata (case_set.hpp) and records
// typed results. units.cpp lists every unit; run_checks calls the scopes in
// the order of Scope and, within a scope item, the units in list order,
// which fixes the ids (group-N, N counting over all checks).
#include <string>
#include <vector>

#include "validation/checks.hpp"

namespace drycell::validation {

enum class Scope {
  Case,        // every case, of either reading (the other reading's groups get "_other_reading")
  Trend,       // every literature direction (reference_data/literature_trends.csv)
  Point,       // every literature point (reference_data/literature_points.csv)
  Literature,  // once, after the points (digitised curves)
  Material,    // apple, then grape: the claims made per material
  Claims,      // once, last: the claims across materials
};

struct CheckInput {
  const std::vector<CaseRun>& all;     // every case
  const std::vector<CaseRun>& judged;  // the cases of cfg.judged_reading, step twins left out
  const std::vector<CaseRun>& twins;   // the step twins of judged cases (validation/step_twins.hpp)
  const Reference& ref;
  const CheckConfig& cfg;
};

// What one call of a unit is about; the field of its scope is set.
struct Item {
  const CaseRun* run = nullptr;
  const RefTrend* trend = nullptr;
  const RefPoint* point = nullptr;
  std::string material;
};

// Numbers the results and marks the required groups.
class Recorder {
 public:
  Recorder(std::vector<CheckResult>& out, const CheckConfig& cfg) : out_(out), cfg_(cfg) {}
  void set_group_suffix(const std::string& s) { suffix_ = s; }
  void set_case(const std::string& name) { case_ = name; }
  // One result; `value` is the number the verdict rests on (NaN: none).
  void add(const std::string& group, const std::string& check, const std::string& subject, Verdict verdict,
           const std::string& measured, const std::string& expected, const std::string& tol,
           const std::string& reason, double value = NAN);

 private:
  std::vector<CheckResult>& out_;
  const CheckConfig& cfg_;
  int n_ = 0;
  std::string suffix_, case_;
};

struct CheckUnit {
  const char* name;
  Scope scope;
  void (*run)(const CheckInput&, const Item&, Recorder&);
};

// Every unit, in report order within its scope (units.cpp).
const std::vector<CheckUnit>& check_units();

// The units, by file.
namespace units {
void consistency(const CheckInput&, const Item&, Recorder&);
void fluid_order(const CheckInput&, const Item&, Recorder&);
void equilibrium(const CheckInput&, const Item&, Recorder&);
void containment(const CheckInput&, const Item&, Recorder&);
void mass_balance(const CheckInput&, const Item&, Recorder&);
void moisture(const CheckInput&, const Item&, Recorder&);
void trend(const CheckInput&, const Item&, Recorder&);
void fresh_shape(const CheckInput&, const Item&, Recorder&);
void endpoint(const CheckInput&, const Item&, Recorder&);
void curve(const CheckInput&, const Item&, Recorder&);
void claim_porous_keeps_area(const CheckInput&, const Item&, Recorder&);
void claim_pores_shrink(const CheckInput&, const Item&, Recorder&);
void claim_pores_of_porous_shrink_less(const CheckInput&, const Item&, Recorder&);
void claim_porosity_falls(const CheckInput&, const Item&, Recorder&);
void claim_perimeter_independent(const CheckInput&, const Item&, Recorder&);
void claim_grape_shrinks_more(const CheckInput&, const Item&, Recorder&);
void claim_apple_directions(const CheckInput&, const Item&, Recorder&);
}  // namespace units

}  // namespace drycell::validation
