#pragma once
// The accuracy-cost study (issue 5): one scene run over a ladder of
// resolutions, time-step fractions and fluid stiffnesses; every run's cost
// (wall time, steps, particles) against its error in every normalised metric,
// porosity and equilibrium pressure, each dryness state, relative to the
// finest run of the ladder (the reference). The study file lists the scenes
// (bench/accuracy/*.toml); each variant is written out as an ordinary case
// file and run by `drycell` through the validation runner, so results are
// reused while nothing changed and any run can be repeated by hand.
#include <string>
#include <vector>

#include "validation/figures/figure_data.hpp"
#include "validation/results.hpp"

namespace drycell::accuracy {

struct SceneSpec {
  std::string key;           // name in the tables
  std::string case_file;     // base case, relative to the repository root
  std::vector<int> resolutions;  // wall particles a hexagon side; the largest is the reference
  int base_resolution = 8;   // where the dt and K ladders run
  double dt_factor = 0.8;    // fraction of the stability limit for the resolution ladder
  std::vector<double> dt_factors;  // extra runs at base_resolution
  std::vector<double> K_factors;   // extra runs at base_resolution, K x factor
  // Settle modes besides "dynamics" ([run] settle, docs/time-to-solution.md):
  // the resolution ladder again in each, against the same dynamics reference.
  std::vector<std::string> settles;
};

struct StudySpec {
  std::string file, name, description;
  std::vector<SceneSpec> scenes;
};

StudySpec load_study(const std::string& path);

struct Variant {
  std::string scene, ladder;  // ladder: resolution | dt | K | settle_<mode>
  std::string settle = "dynamics";
  int resolution = 0;
  double dt_factor = 0, K_factor = 1, K_Pa = 0;
  bool reference = false;
  validation::CaseRun run;
  double dt_s = 0;  // smallest step of the driest state (summary.json)
};

struct StudyOptions {
  std::string root, drycell, runs_dir, out_dir;
  int jobs = 1;
};

// Writes the variant case files (RUNS/cases) and returns the variants, nothing run.
std::vector<Variant> write_variant_cases(const StudySpec& spec, const StudyOptions& opt);
// Writes the variant case files, runs what is out of date, reads the results.
std::vector<Variant> run_study(const StudySpec& spec, const StudyOptions& opt);
// Writes OUT/accuracy_cost.csv (one row per run), accuracy_errors.csv (every
// state and metric), accuracy_orders.csv (observed convergence orders),
// accuracy_table.csv ("for e error you need ...") and accuracy_summary.md,
// and the data of its two figures (fig_accuracy_cost.dat,
// fig_accuracy_convergence.dat). Returns the figures that have a point to
// draw, for the validation report's figure list.
std::vector<validation::Figure> write_study_tables(const StudySpec& spec, const std::vector<Variant>& v,
                                                   const std::string& out_dir);

}  // namespace drycell::accuracy
