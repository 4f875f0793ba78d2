// drycell: run a case file, check it, or list the effects a scene can compose.
//   drycell run CASE.toml [--out DIR] [--threads N] [--quiet] [--resume] [--lowest-state X] [--allow-large]
//   drycell check CASE.toml [--allow-large]
//   drycell probe CASE.toml --from OUT [--steps N] [--every M] [--csv FILE] [--threads N] [--allow-large]
//   drycell effects [--markdown]
// Exit codes: 0 success, 1 a state did not reach equilibrium or went unstable,
// 2 bad input (the message names file, key and reason).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <omp.h>
#include <unistd.h>

#include "driver/probe.hpp"
#include "driver/run.hpp"
#include "io/provenance.hpp"
#include "io/scene.hpp"
#include "model/registry.hpp"

namespace {

int cmd_run(const std::string& case_path, std::string out, int threads, bool quiet, bool resume, double lowest,
            const drycell::LoadOptions& lopt) {
  using namespace drycell;
  Scene sc = load_scene(case_path, lopt);
  // A profile may run only the upper part of a sweep (the states are run in
  // order, each from the previous one's equilibrium, so a prefix is exact).
  const std::vector<double> listed_states = sc.states;
  if (lowest > 0) std::erase_if(sc.states, [&](double x) { return x < lowest - 1e-9; });
  if (threads > 0) omp_set_num_threads(threads);
  if (out.empty()) out = "runs/" + sc.name;
  RunOptions opt;
  opt.out_dir = out;
  opt.resume = resume;
  opt.more_states = sc.states.size() < listed_states.size();
  const bool tty = !quiet && isatty(fileno(stderr));
  auto last = std::chrono::steady_clock::now();
  if (tty) {
    opt.progress = [&](double x, long step, double t, double dist) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::milliseconds(500)) return;
      last = now;
      std::fprintf(stderr, "\r%s  X/X0 %.2f  step %9ld  t %.3e s  distance to equilibrium %9.3g   ",
                   sc.name.c_str(), x, step, t, dist);
    };
  }
  const SweepResult res = run_scene(sc, opt);
  if (tty) std::fprintf(stderr, "\n");
  if (!quiet) {
    for (const auto& r : res.states) {
      std::printf("%s X/X0=%.2f: %s after %ld steps (%.3g s simulated, %.1f s wall)", sc.name.c_str(),
                  r.result.x_nominal, r.result.stop_reason.c_str(), r.result.steps, r.result.sim_time,
                  r.result.wall_time);
      if (r.result.diag.unstable)
        std::printf("; no result (see unstable.xyz and last_good.xyz)\n");  // an unstable state's metrics mean nothing
      else
        std::printf("; A/A0 %.4f P/P0 %.4f measured X/X0 %.3f\n", r.all.A, r.all.P, r.all.x_measured);
    }
    std::printf("results in %s\n", out.c_str());
    if (opt.more_states && res.next)
      std::printf("%s/checkpoint.bin is at the start of X/X0=%.2f: `drycell run %s --resume` with a lower "
                  "--lowest-state (or none) goes on from there\n",
                  out.c_str(), listed_states[sc.states.size()], case_path.c_str());
  }
  for (const auto& r : res.states)
    if (r.result.diag.unstable) std::fprintf(stderr, "drycell: unstable: %s\n", r.result.diag.message.c_str());
  return res.all_equilibrium && res.states.size() == sc.states.size() ? 0 : 1;
}

// Runs the checkpointed state on and writes the per-cell, per-effect power
// (driver/probe.hpp). The run folder and its checkpoint are only read.
int cmd_probe(const std::string& case_path, drycell::ProbeOptions opt, int threads, const drycell::LoadOptions& lopt) {
  using namespace drycell;
  const Scene sc = load_scene(case_path, lopt);
  if (threads > 0) omp_set_num_threads(threads);
  if (opt.csv.empty()) opt.csv = opt.run_dir + "/probe.csv";
  const ProbeResult r = probe_checkpoint(sc, opt);
  if (r.checkpoint_revision != program_identity())
    std::fprintf(stderr, "drycell: note: checkpoint written by %s, probed with %s\n", r.checkpoint_revision.c_str(),
                 program_identity().c_str());
  std::printf("%s X/X0=%.2f: steps %ld to %ld, %s; %ld rows in %s\n", sc.name.c_str(), r.x_over_x0, r.first_step,
              r.last_step, r.stop_reason.c_str(), r.rows, opt.csv.c_str());
  if (r.unstable) std::fprintf(stderr, "drycell: probe went unstable: %s\n", r.stop_reason.c_str());
  return r.unstable ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"DryCell: 2-D SPH-DEM plant tissue drying (Karunasena et al. 2015)"};
  app.require_subcommand(1);
  std::string case_path, out;
  int threads = 0;
  bool quiet = false, resume = false;
  drycell::LoadOptions lopt;
  const char* large_help = "accept a case estimated above the 4096 MiB memory limit (docs/case-files.md)";
  double lowest = 0;
  auto* run = app.add_subcommand("run", "run a case file");
  run->add_option("case", case_path, "case file (.toml)")->required();
  run->add_option("--out", out, "output folder (default runs/<case name>)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)");
  run->add_flag("--quiet", quiet, "no progress or summary lines");
  run->add_flag("--resume", resume, "continue from OUT/checkpoint.bin ([run] checkpoint_interval)");
  run->add_option("--lowest-state", lowest, "run only the states with X/X0 >= this (default: all)")
      ->check(CLI::Range(1e-6, 1.0));
  run->add_flag("--allow-large", lopt.allow_large, large_help);
  auto* check = app.add_subcommand("check", "validate a case file and exit");
  check->add_option("case", case_path, "case file (.toml)")->required();
  check->add_flag("--allow-large", lopt.allow_large, large_help);
  drycell::ProbeOptions popt;
  auto* probe = app.add_subcommand("probe", "run a checkpointed state on and split each cell's power by effect");
  probe->add_option("case", case_path, "case file (.toml) the checkpoint was written for")->required();
  probe->add_option("--from", popt.run_dir, "run folder holding checkpoint.bin")->required();
  probe->add_option("--steps", popt.steps, "steps to run on (default 100000)");
  probe->add_option("--every", popt.every, "steps between rows, a multiple of check_interval (default 100)");
  probe->add_option("--csv", popt.csv, "output file (default FROM/probe.csv)");
  probe->add_option("--threads", threads, "OpenMP threads (default: all cores)");
  probe->add_flag("--allow-large", lopt.allow_large, large_help);
  bool markdown = false;
  auto* effects = app.add_subcommand("effects", "list the effects a case file can name");
  effects->add_flag("--markdown", markdown, "print the effects table of docs/case-files.md");
  CLI11_PARSE(app, argc, argv);
  try {
    if (*run) return cmd_run(case_path, out, threads, quiet, resume, lowest, lopt);
    if (*probe) return cmd_probe(case_path, popt, threads, lopt);
    if (*check) {
      const auto sc = drycell::load_scene(case_path, lopt);
      std::printf("%s: ok (%s, %zu states, %zu effects; estimated %s)\n", case_path.c_str(), sc.scene_kind.c_str(),
                  sc.states.size(), sc.effects_fresh.size(), sc.size.text().c_str());
      return 0;
    }
    if (markdown) {
      std::fputs(drycell::effects_markdown().c_str(), stdout);
      return 0;
    }
    for (const auto& e : drycell::effect_registry()) {
      std::string deps;
      for (const auto& d : e.requires_) deps += (deps.empty() ? " (needs " : ", ") + d;
      std::printf("%-31s %-12s %s%s\n", e.name.c_str(), drycell::group_name(e.group), e.summary.c_str(),
                  deps.empty() ? "" : (deps + ")").c_str());
    }
    return 0;
  } catch (const drycell::CaseError& e) {
    std::fprintf(stderr, "drycell: %s\n", e.what().c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    // Only with --allow-large: the estimate let the case through, the machine could not hold it.
    std::fprintf(stderr, "drycell: %s: out of memory (the case is larger than this machine holds)\n",
                 case_path.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "drycell: %s\n", e.what());
    return 2;
  }
}
