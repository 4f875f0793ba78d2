#include "slurm.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "io/atomic_file.hpp"
#include "io/scene.hpp"

namespace drycell::study {
namespace fs = std::filesystem;

namespace {

// Output and exit status of a shell command.
std::pair<std::string, int> shell(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return {"", 127};
  std::array<char, 4096> buf{};
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  const int st = pclose(p);
  return {out, WIFEXITED(st) ? WEXITSTATUS(st) : 128};
}

std::string quote(const std::string& s) { return validation::shell_quote(s); }

const char* kTaskScript = R"SH(#!/bin/bash
# One task of a DryCell study array (written by drycell-study). Line
# SLURM_ARRAY_TASK_ID + 1 of the task list ($1) is: folder<TAB>key<TAB>command.
set -u
line="$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" "$1")"
IFS=$'\t' read -r folder key cmd <<<"$line"
# A task killed at its time limit left a checkpoint: the next submission
# continues it (same key, same result bit for bit); anything else starts over.
# A continued run that fails (a damaged checkpoint, a full disk) forgets its
# key, so the submission after it starts over instead of failing again.
# Nothing is deleted here but the task's own keys: a fresh drycell run clears
# its earlier results itself, under the folder's lock, so a folder name gone
# wrong cannot empty anything else. The keys change under that same lock
# (flock on .lock, as drycell takes it), let go just before drycell takes it;
# a folder another drycell is writing is left alone.
mkdir -p "$folder" || exit 3
exec 9>>"$folder/.lock"
if ! flock -n 9; then
  echo "task.sh: $folder: cannot take the folder's lock (another drycell run writing to it?)" >&2
  exit 2
fi
resume=0
if [ -f "$folder/checkpoint.bin" ] && [ "$(cat "$folder/input.key.partial" 2>/dev/null)" = "$key" ]; then
  resume=1
  rm -f "$folder/exit_code"
else
  rm -f "$folder/input.key" "$folder/exit_code"
  printf '%s' "$key" >"$folder/input.key.partial"
fi
exec 9>&-
if [ "$resume" = 1 ]; then
  bash -c "$cmd --resume" >>"$folder/log.txt" 2>&1
  rc=$?
  [ "$rc" -le 1 ] || rm -f "$folder/input.key.partial"
else
  bash -c "$cmd" >"$folder/log.txt" 2>&1
  rc=$?
  # A fresh run that failed with no checkpoint to continue forgets its key.
  [ "$rc" -le 1 ] || [ -f "$folder/checkpoint.bin" ] || rm -f "$folder/input.key.partial"
fi
echo "$rc" >"$folder/exit_code"
# 0: every state reached equilibrium; 1: one did not (results are written and
# judged by the report). The key is written last, so a killed task is re-run.
if [ "$rc" -le 1 ]; then printf '%s' "$key" >"$folder/input.key"; rm -f "$folder/input.key.partial"; exit 0; fi
exit "$rc"
)SH";

struct JobRow {
  std::string submission, job_id, task, run;
  Resources res;
  std::string state, exit_code, submitted_at;
};

const char* kHeader = "submission,job_id,task,run,cpus,mem_mb,time_min,state,drycell_exit,submitted_at\n";

std::vector<JobRow> read_jobs(const std::string& path) {
  std::vector<JobRow> rows;
  if (!fs::exists(path)) return rows;
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
    if (f.size() < 10) continue;
    JobRow r{f[0], f[1], f[2], f[3], {std::stoi(f[4]), std::stoi(f[5]), std::stoi(f[6])}, f[7], f[8], f[9]};
    rows.push_back(r);
  }
  return rows;
}

void write_jobs(const std::string& path, const std::vector<JobRow>& rows) {
  std::ostringstream o;
  o << kHeader;
  for (const auto& r : rows)
    o << r.submission << "," << r.job_id << "," << r.task << "," << r.run << "," << r.res.cpus << "," << r.res.mem_mb
      << "," << r.res.time_min << "," << r.state << "," << r.exit_code << "," << r.submitted_at << "\n";
  atomic_write(path, o.str());
}

bool finished_state(const std::string& s) {
  return !s.empty() && s != "PENDING" && s != "RUNNING" && s != "CONFIGURING" && s != "COMPLETING" &&
         s != "SUSPENDED" && s != "REQUEUED" && s != "RESIZING" && s != "SUBMITTED";
}

// State of every task of the listed array jobs: squeue for the live ones,
// then sacct where accounting runs, then the job completion log.
// A task Slurm no longer knows (finished and forgotten, with no completion
// log) is "GONE"; `live` is false when squeue did not answer.
std::map<std::pair<std::string, std::string>, std::string> task_states(const std::set<std::string>& jobs, bool& live) {
  std::map<std::pair<std::string, std::string>, std::string> st;
  live = false;
  if (jobs.empty()) return st;
  std::string ids;
  for (const auto& j : jobs) ids += (ids.empty() ? "" : ",") + j;
  {
    auto [out, rc] = shell("squeue -h -r -o '%F %K %T'");
    live = rc == 0;
    if (rc == 0) {
      std::istringstream in(out);
      for (std::string a, t, s; in >> a >> t >> s;)
        if (jobs.count(a)) st[{a, t}] = s;
    }
  }
  {
    auto [out, rc] = shell("sacct -n -P -X -j " + ids + " --format=JobID,State");
    if (rc == 0 && out.find("disabled") == std::string::npos) {
      std::istringstream in(out);
      for (std::string line; std::getline(in, line);) {
        const auto bar = line.find('|'), us = line.find('_');
        if (bar == std::string::npos || us == std::string::npos || us > bar) continue;
        std::string s = line.substr(bar + 1);
        s = s.substr(0, s.find(' '));  // "CANCELLED by 0"
        st.emplace(std::make_pair(line.substr(0, us), line.substr(us + 1, bar - us - 1)), s);
      }
    }
  }
  {
    auto [cfg, rc] = shell("scontrol show config");
    std::string loc;
    if (rc == 0) {
      std::istringstream in(cfg);
      for (std::string line; std::getline(in, line);)
        if (line.rfind("JobCompLoc", 0) == 0) loc = line.substr(line.find('=') + 1);
    }
    loc.erase(0, loc.find_first_not_of(' '));
    if (!loc.empty() && fs::exists(loc)) {
      std::map<std::pair<std::string, std::string>, std::string> log;
      std::ifstream in(loc);
      for (std::string line; std::getline(in, line);) {
        auto kv = parse_key_values(line);
        if (jobs.count(kv["ArrayJobId"]) && !kv["ArrayTaskId"].empty())
          log.insert_or_assign({kv["ArrayJobId"], kv["ArrayTaskId"]}, kv["JobState"]);  // the last line wins
      }
      for (const auto& e : log) st.insert(e);  // what squeue or sacct said comes first
    }
  }
  return st;
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", std::gmtime(&t));
  return buf;
}

}  // namespace

const char* task_script() { return kTaskScript; }

Resources resources_for(const PlannedRun& r, const SlurmSpec& s) {
  Resources res;
  // Tissues above 20,000 particles gain from a second thread (bench/README.md);
  // smaller ones run best one a core.
  res.cpus = r.particles >= 20000 ? std::max(1, std::min(2, s.max_cpus)) : 1;
  // About 8 kB a particle (state, neighbour lists, writers) over a 256 MB floor, in 64 MB steps.
  const long mb = 256 + (static_cast<long>(r.particles) * 8 + 1023) / 1024;
  res.mem_mb = static_cast<int>((mb + 63) / 64 * 64);
  res.time_min = std::max(s.min_time_min, static_cast<int>(std::ceil(r.estimate_s * s.time_factor / 60.0 / res.cpus)));
  return res;
}

std::map<std::string, std::string> parse_key_values(const std::string& line) {
  std::map<std::string, std::string> kv;
  std::istringstream in(line);
  for (std::string w; in >> w;) {
    const auto eq = w.find('=');
    if (eq != std::string::npos) kv[w.substr(0, eq)] = w.substr(eq + 1);
  }
  return kv;
}

SlurmSummary run_on_slurm(const Plan& plan, const validation::RunnerOptions& ro, bool wait, double poll_s) {
  SlurmSummary sum;
  const std::string dir = plan.dir + "/slurm", jobs_csv = dir + "/jobs.csv";
  fs::create_directories(dir + "/logs");
  std::vector<JobRow> rows = read_jobs(jobs_csv);
  std::set<std::string> known;
  for (const auto& r : rows) known.insert(r.job_id);
  // Refresh the recorded states; what is still queued or running is not submitted again.
  int silent = 0;  // polls in a row without an answer from squeue
  auto refresh = [&]() {
    bool live = false;
    const auto st = task_states(known, live);
    silent = live || known.empty() ? 0 : silent + 1;
    for (auto& r : rows) {
      if (auto it = st.find({r.job_id, r.task}); it != st.end()) r.state = it->second;
      else if (live && !finished_state(r.state)) r.state = "GONE";
    }
    for (auto& r : rows) {
      const std::string ec = plan.runs_dir() + "/" + r.run + "/exit_code";
      if (finished_state(r.state) && r.exit_code.empty() && fs::exists(ec)) {
        std::string e = read_file(ec);
        while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
        r.exit_code = e;
      }
    }
  };
  refresh();
  std::set<std::string> active;
  for (const auto& r : rows)
    if (!finished_state(r.state)) active.insert(r.run);

  std::map<Resources, std::vector<const PlannedRun*>> todo;
  for (const auto& r : plan.runs) {
    const std::string folder = plan.runs_dir() + "/" + r.name;
    const Scene sc = load_scene(r.case_file);
    if (validation::results_current(folder, validation::run_key(r.case_file, sc.material_file, ro))) {
      ++sum.current;
      continue;
    }
    if (active.count(r.name)) {
      ++sum.waited_for;
      continue;
    }
    todo[resources_for(r, plan.spec.slurm)].push_back(&r);
  }
  atomic_write(dir + "/task.sh", kTaskScript);
  fs::permissions(dir + "/task.sh", fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                        fs::perms::others_read | fs::perms::others_exec);
  int submission = 0;
  for (const auto& r : rows) submission = std::max(submission, std::stoi(r.submission));
  ++submission;
  std::set<std::string> mine;
  int group = 0;
  for (const auto& [res, list] : todo) {
    const std::string tasks = dir + "/tasks_" + std::to_string(submission) + "_" + std::to_string(group++) + ".txt";
    std::ostringstream t;
    for (const PlannedRun* r : list) {
      const std::string folder = plan.runs_dir() + "/" + r->name;
      const Scene sc = load_scene(r->case_file);
      t << folder << "\t" << validation::run_key(r->case_file, sc.material_file, ro) << "\t"
        << validation::drycell_command(ro, r->case_file, folder, res.cpus) << "\n";
    }
    atomic_write(tasks, t.str());
    std::string cmd = "sbatch --parsable --array=0-" + std::to_string(list.size() - 1) + " --job-name=" +
                      quote("drycell-" + plan.spec.name) + " --cpus-per-task=" + std::to_string(res.cpus) +
                      " --mem=" + std::to_string(res.mem_mb) + " --time=" + std::to_string(res.time_min) +
                      " --output=" + quote(dir + "/logs/%A_%a.out") + " --chdir=" + quote(plan.dir);
    if (!plan.spec.slurm.partition.empty()) cmd += " --partition=" + quote(plan.spec.slurm.partition);
    if (!plan.spec.slurm.account.empty()) cmd += " --account=" + quote(plan.spec.slurm.account);
    for (const auto& e : plan.spec.slurm.extra) {
      cmd += ' ';
      cmd += quote(e);
    }
    cmd += " " + quote(dir + "/task.sh") + " " + quote(tasks);
    auto [out, rc] = shell(cmd);
    if (rc != 0) throw std::runtime_error("sbatch failed (exit " + std::to_string(rc) + "): " + out);
    std::string id = out.substr(0, out.find_first_of(";\n"));
    sum.job_ids.push_back(id);
    known.insert(id), mine.insert(id);
    for (size_t k = 0; k < list.size(); ++k)
      rows.push_back({std::to_string(submission), id, std::to_string(k), list[k]->name, res, "SUBMITTED", "", now_text()});
    sum.submitted += static_cast<int>(list.size());
    std::fprintf(stderr, "study: submitted job array %s: %zu tasks, %d cpus, %d MB, %d min each\n", id.c_str(),
                 list.size(), res.cpus, res.mem_mb, res.time_min);
  }
  write_jobs(jobs_csv, rows);
  while (wait) {
    refresh();
    write_jobs(jobs_csv, rows);
    bool pending = false;
    for (const auto& r : rows) pending = pending || !finished_state(r.state);
    if (!pending) break;
    if (silent * poll_s > 300)
      throw std::runtime_error("squeue has not answered for 5 minutes; the jobs in " + jobs_csv +
                               " may still run: run the study again to go on waiting");
    std::this_thread::sleep_for(std::chrono::duration<double>(poll_s));
  }
  for (const auto& r : rows)
    if (mine.count(r.job_id)) (r.state == "COMPLETED" ? sum.completed : sum.not_completed)++;
  return sum;
}

}  // namespace drycell::study
