#include "runner.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>

#include "io/atomic_file.hpp"
#include "io/run_folder.hpp"
#include "io/scene.hpp"

namespace drycell::validation {
namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

namespace {

std::string quote(const std::string& s) { return shell_quote(s); }

}  // namespace

void set_metadata(CaseRun& r, const Scene& sc, double lowest_state) {
  r.name = sc.name;
  r.material = sc.material.name;
  r.scene = sc.scene_kind;
  r.planned_states.clear();
  for (double x : sc.states)
    if (x >= lowest_state - 1e-9) r.planned_states.push_back(x);
  r.expected_states = static_cast<int>(r.planned_states.size());
  r.removed_cells = static_cast<int>(sc.layout.removed.size());
  r.layout_cells = 0;
  for (int n : sc.layout.row_counts) r.layout_cells += n;
  r.per_side = sc.layout.per_side;
  r.dt_factor = sc.run.dt > 0 ? 0.0 : sc.run.dt_factor;
  // From the case file, as its summary.json says it (a run whose summaries
  // cannot be read keeps the case's reading, not CaseRun's default).
  r.reading = sc.drying.reading == DryingReading::TurgorControlled ? "turgor_controlled" : "prescribed_moisture";
  parse_case_name(r);
}

std::string input_key(const std::string& case_file, const std::string& material_file, const std::string& program) {
  return files_digest({case_file, material_file, program});
}

std::string run_key(const std::string& case_path, const std::string& material_file, const RunnerOptions& opt) {
  std::string key = input_key(case_path, material_file, opt.drycell);
  if (opt.lowest_state > 0) key += kLowestStateTag + std::to_string(opt.lowest_state);
  return key;
}

bool results_current(const std::string& folder, const std::string& key) {
  const std::string key_file = folder + "/input.key";
  return fs::exists(key_file) && fs::exists(folder + "/sweep.csv") && read_file(key_file) == key;
}

bool run_resumable(const std::string& folder, const std::string& key) {
  const std::string partial = folder + "/" + kPartialKeyFile;
  return fs::exists(folder + "/checkpoint.bin") && fs::exists(partial) && read_file(partial) == key;
}

namespace {

// The key without its lowest_state option, and that option (0: every state).
std::pair<std::string, double> split_key(const std::string& key) {
  const size_t at = key.find(kLowestStateTag);
  if (at == std::string::npos) return {key, 0.0};
  try {
    return {key.substr(0, at), std::stod(key.substr(at + std::string(kLowestStateTag).size()))};
  } catch (const std::exception&) {
    return {key, 0.0};  // not a key run_key wrote: matches nothing but itself
  }
}

}  // namespace

std::string key_inputs(const std::string& key) { return split_key(key).first; }
double key_lowest_state(const std::string& key) { return split_key(key).second; }

bool continues_sweep(const std::string& donor_key, const std::string& key) {
  const auto [donor_base, donor_lowest] = split_key(donor_key);
  const auto [base, lowest] = split_key(key);
  return donor_base == base && donor_lowest > 0 && (lowest == 0 || donor_lowest > lowest + 1e-9);
}

namespace {

bool take_shallower_sweep(const std::string& folder, const std::string& key, const std::string& donor) {
  const std::string donor_key_file = donor + "/input.key";
  if (!fs::exists(donor + "/checkpoint.bin") || !fs::exists(donor + "/sweep.csv") || !fs::exists(donor_key_file))
    return false;
  if (!continues_sweep(read_file(donor_key_file), key)) return false;
  try {
    RunFolderLock donor_in_use(donor);  // nothing half-written is copied
    clear_run_results(folder);
    fs::remove(folder + "/" + kPartialKeyFile);
    fs::remove(folder + "/log.txt");
    for (const auto& e : fs::directory_iterator(donor)) {
      const std::string name = e.path().filename().string();
      if (name == ".lock" || name == "input.key" || name == kPartialKeyFile) continue;
      fs::copy(e.path(), fs::path(folder) / name, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
  } catch (const std::runtime_error&) {
    return false;  // the donor is being written (or could not be read): run this one afresh
  }
  atomic_write(folder + "/" + kPartialKeyFile, key);
  return true;
}

}  // namespace

FolderStart start_run_folder(const std::string& folder, const std::string& key,
                             const std::vector<std::string>& shallower) {
  if (results_current(folder, key)) return FolderStart::Reuse;
  if (run_resumable(folder, key)) return FolderStart::Resume;
  for (const std::string& donor : shallower)
    if (take_shallower_sweep(folder, key, donor)) return FolderStart::Resume;
  fs::remove(folder + "/input.key");
  atomic_write(folder + "/" + kPartialKeyFile, key);
  return FolderStart::Fresh;
}

std::string drycell_command(const RunnerOptions& opt, const std::string& case_path, const std::string& folder,
                            int threads) {
  return quote(opt.drycell) + " run " + quote(case_path) + " --out " + quote(folder) + " --threads " +
         std::to_string(threads) + " --quiet" +
         (opt.lowest_state > 0 ? " --lowest-state " + std::to_string(opt.lowest_state) : std::string());
}

std::vector<std::string> sibling_folders(const std::string& runs_dir, const std::string& folder) {
  std::vector<std::string> out;
  const fs::path parent = fs::path(runs_dir).parent_path(), name = fs::path(folder).filename();
  std::error_code ec;
  if (parent.empty() || !fs::is_directory(parent, ec)) return out;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    if (!e.is_directory() || fs::equivalent(e.path(), runs_dir, ec)) continue;
    if (fs::is_directory(e.path() / name, ec)) out.push_back((e.path() / name).string());
  }
  std::sort(out.begin(), out.end());  // the same donor whatever the directory order
  return out;
}

void run_cases(std::vector<CaseRun>& runs, const RunnerOptions& opt) {
  std::vector<size_t> todo;
  std::vector<std::string> keys(runs.size());
  std::vector<double> cost(runs.size(), 0.0);  // particles x states: run the largest first
  for (size_t k = 0; k < runs.size(); ++k) {
    CaseRun& r = runs[k];
    const Scene sc = load_scene(opt.root + "/" + r.case_file);  // bad input stops here, with its message
    set_metadata(r, sc, opt.lowest_state);
    r.folder = opt.runs_dir + "/" + sc.name;
    keys[k] = run_key(opt.root + "/" + r.case_file, sc.material_file, opt);
    int cells = 0;
    for (int n : sc.layout.row_counts) cells += n;
    cost[k] = static_cast<double>(cells) * sc.layout.per_side * sc.layout.per_side * r.expected_states;
    r.reused = results_current(r.folder, keys[k]);
    if (!r.reused) todo.push_back(k);
  }
  // Run folders are named by [case] name: two cases of one name would share
  // one, and one worker would empty it under the other.
  for (size_t a = 0; a < runs.size(); ++a)
    for (size_t b = a + 1; b < runs.size(); ++b)
      if (runs[a].folder == runs[b].folder)
        throw CaseError{opt.root + "/" + runs[b].case_file, "case.name",
                        "'" + runs[b].name + "' is also the name of " + runs[a].case_file + ": their runs would share " +
                            runs[a].folder};
  // Largest cases first, so the small ones fill the tail and no core idles.
  std::stable_sort(todo.begin(), todo.end(), [&](size_t a, size_t b) { return cost[a] > cost[b]; });
  std::atomic<size_t> next{0};
  std::mutex io;
  std::string worker_error;  // the first error a worker met (a thread must not throw)
  auto worker = [&]() {
    for (size_t q; (q = next++) < todo.size();) try {
      const size_t k = todo[q];
      CaseRun& r = runs[k];
      // An interrupted long sweep continues from its checkpoint (the result is
      // the same bit for bit, D23); anything else starts over. The earlier
      // results are cleared by drycell itself, under the folder's lock
      // (clear_run_results), so a runner never empties a folder another
      // drycell is writing (that run is refused instead, exit 2).
      fs::create_directories(r.folder);
      FolderStart start = FolderStart::Fresh;
      try {
        // Nothing in a folder another drycell is writing is touched (its log,
        // its keys): the folder's lock, held while the keys change and let go
        // just before drycell takes it.
        RunFolderLock in_use(r.folder);
        start = start_run_folder(r.folder, keys[k], sibling_folders(opt.runs_dir, r.folder));
      } catch (const std::runtime_error& e) {
        r.exit_code = 2;
        std::lock_guard<std::mutex> lock(io);
        std::fprintf(stderr, "validate: %-28s not run: %s\n", r.name.c_str(), e.what());
        continue;
      }
      if (start == FolderStart::Reuse) {
        // Another runner finished this case since the look at the start
        // (a second profile beside this one): its results are this key's.
        r.reused = true;
        std::lock_guard<std::mutex> lock(io);
        std::fprintf(stderr, "validate: %-28s finished meanwhile by another run: reused\n", r.name.c_str());
        continue;
      }
      const bool resume = start == FolderStart::Resume;
      r.resumed = resume;
      const std::string cmd = drycell_command(opt, opt.root + "/" + r.case_file, r.folder, 1) +
                              (resume ? " --resume >> " : " > ") + quote(r.folder + "/log.txt") + " 2>&1";
      const int st = std::system(cmd.c_str());
      r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
      if (r.exit_code == 0 || r.exit_code == 1) {
        // 1: a state did not reach equilibrium; the checks judge it. The key is
        // written last, so an interrupted run is never reused.
        atomic_write(r.folder + "/input.key", keys[k]);
        fs::remove(r.folder + "/" + kPartialKeyFile);
      } else if (resume || !fs::exists(r.folder + "/checkpoint.bin")) {
        // A run that failed forgets its key: a continued one (a damaged
        // checkpoint, a full disk) starts over next time instead of failing
        // again, and a fresh one that stopped with nothing to continue (bad
        // input, a folder it could not clear) leaves no key beside the
        // earlier run's results. One killed with a checkpoint keeps it.
        fs::remove(r.folder + "/" + kPartialKeyFile);
      }
      std::lock_guard<std::mutex> lock(io);
      std::fprintf(stderr, "validate: %-28s exit %d%s\n", r.name.c_str(), r.exit_code,
                   resume ? " (continued from its checkpoint)" : "");
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(io);
      if (worker_error.empty()) worker_error = runs[todo[q]].folder + ": " + e.what();
      next = todo.size();  // the other workers finish their case and stop
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, opt.jobs); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (!worker_error.empty()) throw std::runtime_error(worker_error);
  for (auto& r : runs) {
    if (r.exit_code >= 2 && opt.keep_going) continue;
    if (r.exit_code >= 2)
      throw std::runtime_error("case " + r.case_file + " failed to run (exit " + std::to_string(r.exit_code) + "), see " +
                               r.folder + "/log.txt");
    read_results(r);
  }
}

}  // namespace drycell::validation
