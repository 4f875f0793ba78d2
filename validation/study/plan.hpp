#pragma once
// A study expanded into runs: one case file per run (and a material copy per
// varied value) in STUDY_DIR/cases/, each loaded by the case loader before
// it is planned, and the plan written as STUDY_DIR/plan.csv and plan.json.
#include <cstdint>
#include <string>
#include <vector>

#include "spec.hpp"
#include "validation/results.hpp"

namespace drycell::study {

struct PlannedRun {
  std::string name;        // the case name and the run folder's name
  std::string material;    // the material's name (apple, grape)
  std::string level;       // porosity level (or "base")
  int removed = 0;         // cells removed
  int layout = 0;          // index within the level
  uint64_t seed = 0;       // the layout's seed (0: not drawn)
  std::vector<int> cells;  // removed cells
  int resolution = 0;      // wall particles per side
  std::string parameter;   // "" for the base parameters
  double value = 0, base_value = 0;
  bool ensemble = true;    // base parameters: part of the porosity ensemble
  std::string case_file, material_file;  // absolute paths
  long particles = 0;
  int states = 0;
  double estimate_s = 0;   // one core
};

struct Plan {
  StudySpec spec;
  std::string dir;          // the study folder (absolute)
  std::vector<PlannedRun> runs;
  std::vector<std::string> materials;  // in the order of the base cases
  std::vector<int> base_resolution;    // per material: where the parameter axes run
  std::string runs_dir() const { return dir + "/runs"; }
};

// Writes the case and material files and returns the plan; throws
// drycell::CaseError for bad input (a generated case the loader rejects included).
Plan make_plan(const StudySpec& spec, const std::string& root, const std::string& study_dir);
void write_plan_files(const Plan& plan);
// The runs as the validation runner takes them (case paths relative to root).
std::vector<validation::CaseRun> case_runs(const Plan& plan, const std::string& root);

}  // namespace drycell::study
