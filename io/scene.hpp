#pragma once
// A scene is a validated case file: everything a run needs, typed.
#include <string>
#include <vector>

#include "model/drying.hpp"
#include "model/geometry.hpp"
#include "model/material.hpp"
#include "model/run_state.hpp"
#include "model/state.hpp"
#include "model/sweep.hpp"
#include "size_estimate.hpp"

namespace drycell {

struct Scene {
  std::string name;
  std::string description;
  std::string case_file;      // path as given
  std::string material_file;  // resolved path
  Material material;
  std::string scene_kind;     // single_cell | tissue
  Layout layout;
  std::vector<double> states; // X/X0, first is 1.0, decreasing
  DryingControl drying;
  bool stop_on_failure = true;
  RunControl run;
  double relaxation_time = 0;  // [run] relaxation_time, for relaxation_damping
  kernel::Kind kernel = kernel::Kind::Quartic;  // [run] kernel (D34)
  // [run] settle: "dynamics" integrates physical time to each equilibrium;
  // "fast" takes a quicker path ([run.fast]): turgid areas and perimeters
  // land within 1e-3 of the dynamics', pores and wrinkled dried states move
  // by up to 6e-3 (docs/time-to-solution.md).
  bool fast_settle = false;
  struct FastSettle {
    double viscosity_factor = 0.1;  // mu while settling (static equilibria do not depend on mu)
    double osmosis_factor = 2;      // L_p likewise (osmosis settles where P = -Pi whatever L_p)
    double wall_inertia = 5;        // wall particles' inertia (no force depends on it)
  } fast;
  std::vector<std::string> effects_fresh;  // composed for X/X0 = 1
  std::vector<std::string> effects_dried;  // composed for X/X0 < 1
  SizeEstimate size;                       // what a run will cost (io/size_estimate.hpp)
};

struct LoadOptions {
  // Accept a case estimated above kDefaultMemoryLimit (`--allow-large`).
  bool allow_large = false;
};

// Thrown for any problem in a case or material file: file, key and reason.
struct CaseError {
  std::string file, key, reason;
  std::string what() const { return file + ": " + key + ": " + reason; }
};

Scene load_scene(const std::string& case_path, const LoadOptions& opt = {});
// Why a list of dryness states is not a sweep ("" when it is): the loader's
// rule for [drying] states, shared with the study files that set them.
std::string drying_states_problem(const std::vector<double>& states);

// What the drying sweep (model/sweep.hpp) reads of a scene.
SweepPlan sweep_plan(const Scene& sc);
// The set-up state a scene's sweep starts from (and checkpoints are read
// against): the one copy of the set-up the run, the probe, the benchmarks
// and the tests share.
State scene_start_state(const Scene& sc);
Material load_material(const std::string& path);

}  // namespace drycell
