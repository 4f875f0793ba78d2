// drycell-study: plan, run and report a study (studies/*.toml; docs/studies.md).
//   drycell-study studies/smoke.toml                     # local engine: the parallel runner
//   drycell-study studies/smoke.toml --engine slurm      # job arrays through sbatch, waits for them
//   drycell-study studies/porosity.toml --plan-only      # the runs and their cost, nothing run
// Exit: 0 every run has results; 1 a run failed (the report covers the others) or the figures failed;
// 2 bad input (study, case or material file) or the engine failed.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "io/scene.hpp"
#include "plan.hpp"
#include "report.hpp"
#include "slurm.hpp"
#include "spec.hpp"
#include "validation/runner.hpp"

namespace fs = std::filesystem;
using namespace drycell;
using namespace drycell::study;

#ifndef DRYCELL_SOURCE_DIR
#define DRYCELL_SOURCE_DIR "."
#endif

int main(int argc, char** argv) {
  CLI::App app{"Plan, run and report a DryCell study"};
  std::string file, engine = "local", out, build = "build", root = DRYCELL_SOURCE_DIR;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool plan_only = false, no_wait = false, no_figures = false;
  app.add_option("study", file, "study file (studies/*.toml)")->required();
  app.add_option("--engine", engine, "local (default) or slurm")->check(CLI::IsMember({"local", "slurm"}));
  app.add_option("--out", out, "study folder (default ROOT/runs/studies/<name>); on a cluster, a shared path");
  app.add_option("--build", build, "build folder holding app/drycell");
  app.add_option("--root", root, "repository root (base case paths are relative to it)");
  app.add_option("--jobs", jobs, "local engine: cases at once");
  app.add_flag("--plan-only", plan_only, "write the case files and plan.csv, print the cost, run nothing");
  app.add_flag("--no-wait", no_wait, "slurm engine: submit and return (run again to gather and report)");
  app.add_flag("--no-figures", no_figures, "write the report's CSV and summary.md only");
  CLI11_PARSE(app, argc, argv);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const StudySpec spec = load_study_file(file);
    const std::string dir = out.empty() ? root + "/runs/studies/" + spec.name : out;
    const Plan plan = make_plan(spec, root, dir);
    write_plan_files(plan);
    validation::RunnerOptions ro;
    ro.drycell = fs::absolute(build + "/app/drycell").lexically_normal().string();
    ro.root = root, ro.runs_dir = plan.runs_dir(), ro.jobs = jobs, ro.keep_going = true;
    if (!fs::exists(ro.drycell)) throw CaseError{ro.drycell, "--build", "drycell program not found"};
    int current = 0;
    double todo_s = 0, total_s = 0;
    for (const auto& r : plan.runs) {
      const Scene sc = load_scene(r.case_file);
      const bool done = validation::results_current(plan.runs_dir() + "/" + r.name,
                                                    validation::run_key(r.case_file, sc.material_file, ro));
      current += done ? 1 : 0;
      todo_s += done ? 0 : r.estimate_s;
      total_s += r.estimate_s;
    }
    std::printf("study %s: %zu runs (%d current, %zu to run) in %s\n", spec.name.c_str(), plan.runs.size(), current,
                plan.runs.size() - current, plan.dir.c_str());
    std::printf("study %s: estimate %.1f core-hours in all, %.1f to run (%.1f h on %d cores)\n", spec.name.c_str(),
                total_s / 3600, todo_s / 3600, todo_s / 3600 / std::max(1, jobs), std::max(1, jobs));
    if (plan_only) return 0;

    std::vector<validation::CaseRun> runs = case_runs(plan, root);
    if (engine == "local") {
      validation::run_cases(runs, ro);
    } else {
      const SlurmSummary s = run_on_slurm(plan, ro, !no_wait);
      std::printf("study %s: slurm: %d current, %d submitted, %d waited for; %d tasks COMPLETED, %d not\n",
                  spec.name.c_str(), s.current, s.submitted, s.waited_for, s.completed, s.not_completed);
      if (no_wait) return 0;
      for (size_t k = 0; k < runs.size(); ++k) {
        runs[k].name = plan.runs[k].name;
        runs[k].folder = plan.runs_dir() + "/" + plan.runs[k].name;
        // Only a task that finished writes the key (task.sh): a task killed at
        // its time limit leaves a partial sweep.csv, an old folder a stale one.
        const Scene sc = load_scene(plan.runs[k].case_file);
        if (validation::results_current(runs[k].folder,
                                        validation::run_key(plan.runs[k].case_file, sc.material_file, ro)))
          validation::read_results(runs[k]);
      }
    }
    int failed = 0;
    for (size_t k = 0; k < runs.size(); ++k)
      if (runs[k].states.empty()) {
        ++failed;
        std::fprintf(stderr, "study: %s has no results (see %s/log.txt)\n", plan.runs[k].name.c_str(),
                     (plan.runs_dir() + "/" + plan.runs[k].name).c_str());
      }
    const std::string rep = plan.dir + "/report";
    write_report(plan, runs, rep);
    int fig = 0;
    if (!no_figures) {
      const std::string cmd = "sh '" + root + "/reports/study_figures.sh' '" + rep + "'";
      fig = std::system(cmd.c_str());
    }
    std::printf("study %s: report in %s (%.0f s)%s\n", spec.name.c_str(), rep.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                fig ? "; figures FAILED" : "");
    return failed || fig ? 1 : 0;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "drycell-study: %s\n", e.what().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "drycell-study: %s\n", e.what());
    return 2;
  }
}
