#pragma once
// Runs the cases of a profile through the `drycell` program, in parallel,
// reusing a case's results when neither its case file, its material file nor
// the program has changed since they were made.
#include <string>
#include <vector>

#include "io/scene.hpp"
#include "results.hpp"

namespace drycell::validation {

struct RunnerOptions {
  std::string drycell;   // path of the drycell program
  std::string root;      // repository root (case paths are relative to it)
  std::string runs_dir;  // where run folders go
  int jobs = 1;          // cases at once
  double lowest_state = 0;  // run only states with X/X0 >= this (0: all)
  bool keep_going = false;  // a case that fails to run (exit >= 2) is reported, not thrown
};

// The key a run folder was started with; input.key (written last) marks it finished.
inline constexpr const char* kPartialKeyFile = "input.key.partial";
// run_key's mark of the profile's lowest_state, after the inputs' digest.
inline constexpr const char* kLowestStateTag = " lowest_state ";

// What the checks select by (material, scene, pores, layout, resolution,
// planned states down to lowest_state), from the case's scene.
void set_metadata(CaseRun& r, const Scene& sc, double lowest_state = 0);
// Fills runs (name, folder, flags) and runs what is out of date.
void run_cases(std::vector<CaseRun>& runs, const RunnerOptions& opt);
// Content hash of the inputs and the program that a run folder depends on.
std::string input_key(const std::string& case_file, const std::string& material_file, const std::string& program);
// The key run_cases keeps in FOLDER/input.key: input_key and the options that change results.
std::string run_key(const std::string& case_path, const std::string& material_file, const RunnerOptions& opt);
// True when FOLDER holds finished results made with this key (nothing to run).
bool results_current(const std::string& folder, const std::string& key);
// True when FOLDER holds an interrupted run of this key that can continue:
// the key it was started with (FOLDER/input.key.partial, written before the
// run) and the checkpoint it left ([run] checkpoint_interval). A run started
// with other inputs, or killed before its first checkpoint, starts again.
bool run_resumable(const std::string& folder, const std::string& key);
// How a worker starts a case in FOLDER, decided under the folder's lock just
// before it runs (another runner may have finished or started the case since
// run_cases first looked): Reuse its finished results, Resume its checkpoint,
// or Fresh: the finished key removed and the partial one written.
// A folder that holds neither may take a shallower sweep of the same case
// from SHALLOWER (the same case's folders of the other profiles): a finished
// run of this case, program and material whose key differs only in a higher
// lowest_state, and that left its checkpoint at the start of the first state
// it left out (drycell run --lowest-state). Its results and checkpoint are
// copied in (the donor is not changed) and the sweep goes on from there:
// Resume, the same bits as one uninterrupted sweep (Checkpoint.ASweepCutShortGoesOnAsOne).
enum class FolderStart { Reuse, Resume, Fresh };
FolderStart start_run_folder(const std::string& folder, const std::string& key,
                             const std::vector<std::string>& shallower = {});
// A run key's two parts: the inputs' digest (input_key) and the lowest_state
// it was made with (0: every state of the case).
std::string key_inputs(const std::string& key);
double key_lowest_state(const std::string& key);
// True when DONOR_KEY is KEY's run cut short at a higher lowest_state (KEY may run every state).
bool continues_sweep(const std::string& donor_key, const std::string& key);
// The folders of the same name as FOLDER in the other folders beside RUNS_DIR
// (runs/validation/<profile>/<case>: the case's runs under the other profiles).
std::vector<std::string> sibling_folders(const std::string& runs_dir, const std::string& folder);
// A word for sh: single-quoted, a ' inside written '\'' (a path may hold one).
std::string shell_quote(const std::string& s);
// The command that runs one case into FOLDER (no redirection). Every engine
// runs exactly this, so results do not depend on where a case ran.
std::string drycell_command(const RunnerOptions& opt, const std::string& case_path, const std::string& folder,
                            int threads);

}  // namespace drycell::validation
