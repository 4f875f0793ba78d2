#pragma once
// Step twins: a listed case run once more at another dt_factor ([noise] of a
// profile). A quasi-static end point still moves with the step (the path a
// dried wall folds along; docs/time-to-solution.md), and a single cell has no
// cell scatter to measure that by: without a twin its claims would be decided
// against a margin of 0. The twin is the same case file but for three keys
// (its [case] name, the material's absolute path, [run] dt_factor).
#include <string>
#include <vector>

#include "profile.hpp"
#include "results.hpp"

namespace drycell::validation {

// The folder (under a profile's run folder) its twins' case files go in.
inline constexpr const char* kStepTwinCases = "step_twin_cases";
// True for a case file written there: a twin, whatever its run folder says.
bool is_step_twin_case(const std::string& case_file);

// The twin's [case] name: "<name>_dt<factor>", e.g. apple_x08_quick_dt0p6.
std::string step_twin_name(const std::string& case_name, double dt_factor);

// Writes the profile's twin case files into CASES_DIR (a file already holding
// the same text is left as it is, so its run stays current) and returns one
// unrun CaseRun per twin, case_file relative to ROOT. Throws CaseError (the
// case file, [run] dt, reason) for a case with a fixed step or one already at
// the twin's dt_factor: its twin would measure nothing; and for a case whose
// [case] name, material or [run] dt_factor is not on a line of its own
// (study::set_key edits lines, it adds none: the library's cases have all three).
std::vector<CaseRun> write_step_twins(const Profile& p, const std::string& root, const std::string& cases_dir);

// After run_cases: each twin takes the variant and resolution label of the
// case it repeats (its own name would read as another resolution) and the
// name of that case in step_twin_of.
void adopt_primaries(std::vector<CaseRun>& twins, const std::vector<CaseRun>& primaries);

// The twin of C among TWINS (nullptr if it has none).
const CaseRun* step_twin(const std::vector<CaseRun>& twins, const CaseRun* c);

}  // namespace drycell::validation
