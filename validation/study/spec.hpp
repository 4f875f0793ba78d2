#pragma once
// A study file (studies/*.toml): base cases and the axes to vary. See
// docs/studies.md for every key.
#include <cstdint>
#include <string>
#include <vector>

namespace drycell::study {

struct Level {
  std::string name;  // in run names: apple_<name>_L03_k6
  int removed = 0;   // interior cells removed at random (0: the dense tissue, one layout)
  int layouts = 1;   // random layouts of this level
};

struct ParameterAxis {
  std::string name;            // a key of the material file's [parameters] or [calibration]
  std::vector<double> values;   // absolute values (values = [...] or range = [low, high, n])
  std::vector<double> factors;  // or multiples of each material's own value (factors = [...])
};

struct SlurmSpec {
  std::string partition, account;  // empty: the cluster's default
  std::vector<std::string> extra;  // more sbatch options, verbatim
  double time_factor = 3.0;        // --time = this x the estimate, at least min_time_min
  int min_time_min = 10;
  int max_cpus = 2;                // threads a task may use
};

struct StudySpec {
  std::string file, name, description;
  std::vector<std::string> base_cases;  // relative to the repository root, one per material
  std::vector<double> states;           // empty: each base case's own
  uint64_t seed = 0;
  std::vector<Level> levels;            // empty: the base case's own pores only
  std::vector<int> resolutions;         // empty: the base case's own
  std::vector<ParameterAxis> parameters;
  std::vector<std::string> sensitivity_levels;  // where parameter variations run (default: every level)
  int sensitivity_layouts = 1;                  // on this many layouts of each
  double seconds_per_particle_state = 0.025;  // the plan's cost estimate (one core; docs/studies.md)
  SlurmSpec slurm;
};

// Throws drycell::CaseError (file, key, reason) on any problem.
StudySpec load_study_file(const std::string& path);

}  // namespace drycell::study
