#pragma once
// A validation profile (validation/profiles/*.toml): which cases run, how
// low their sweeps go, which checks are required and which reading the
// literature and claim checks judge. Every key is checked when the file is
// read, before anything runs: a typo in a required group would otherwise
// make that check silently optional.
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace drycell::validation {

struct Profile {
  std::string file;                 // the profile's path
  std::string name, description;
  std::vector<std::string> cases;   // case files, relative to the repository root
  double lowest_state = 0;          // run only states with X/X0 >= this (0: all)
  std::set<std::string> required;   // check groups whose FAIL fails the run
  std::string judged_reading = "prescribed_moisture";  // the library's default reading
  std::optional<std::string> accuracy_study;  // bench/accuracy/*.toml, relative to the root
  // [noise]: cases of the list run once more at another dt_factor (their step
  // twins, validation/step_twins.hpp), so that a claim on them has a margin
  // for how far its numbers move with the step alone.
  std::vector<std::string> step_twins;
  double step_twin_dt_factor = 0;
};

// Reads and checks a profile; `root` resolves the case and study paths,
// which must exist. Bad input throws drycell::CaseError (file, key, reason).
// `fallback_name` names a profile whose [profile] name is not given.
Profile load_profile(const std::string& path, const std::string& root, const std::string& fallback_name);

}  // namespace drycell::validation
