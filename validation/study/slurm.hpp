#pragma once
// The slurm engine: the runs of a plan that are not current (missing, or
// failed: no input.key matching their inputs) go to Slurm as job arrays, one
// case a task, one array per resource class (usually one per study). Each
// task runs the same `drycell run` command as the local engine and writes the
// same input.key, so the results and the cache are the same. Job ids and
// task states are kept in STUDY/slurm/jobs.csv; the task script, the task
// lists and the logs in STUDY/slurm/. Nothing outside the study folder.
#include <map>
#include <string>
#include <vector>

#include "plan.hpp"
#include "validation/runner.hpp"

namespace drycell::study {

struct Resources {
  int cpus = 1, mem_mb = 256, time_min = 10;
  bool operator<(const Resources& o) const {
    return std::tie(cpus, mem_mb, time_min) < std::tie(o.cpus, o.mem_mb, o.time_min);
  }
};
// From the case size: threads for large cases, memory from the particle
// count, time from the plan's estimate times the study's safety factor.
Resources resources_for(const PlannedRun& r, const SlurmSpec& s);
// The bash script one array task runs (task.sh): line SLURM_ARRAY_TASK_ID + 1
// of its task list ($1) is folder<TAB>key<TAB>command. Exposed for its test.
const char* task_script();

// One line of `scontrol -o show job`, or of the jobcomp/filetxt log, as key -> value.
std::map<std::string, std::string> parse_key_values(const std::string& line);

struct SlurmSummary {
  int current = 0, submitted = 0, waited_for = 0;
  std::vector<std::string> job_ids;
  int completed = 0, not_completed = 0;  // tasks of this call, by their Slurm state
};
// Submits what is not current, waits (when `wait`) until Slurm has finished
// it, and records the task states. Throws std::runtime_error when sbatch fails.
SlurmSummary run_on_slurm(const Plan& plan, const validation::RunnerOptions& ro, bool wait, double poll_s = 2.0);

}  // namespace drycell::study
