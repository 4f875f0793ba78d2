// drycell-validate: run a validation profile (quick by default), judge the
// results against the literature and the paper's claims, write the report.
//   drycell-validate --profile quick --build build
// Exit: 0 every required check passed; 1 a required check failed or the figures failed;
// 2 bad input (profile, case or reference file).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <fstream>
#include <iterator>

#include "validation/accuracy/accuracy_study.hpp"
#include "checks.hpp"
#include "io/scene.hpp"
#include "profile.hpp"
#include "report_data.hpp"
#include "runner.hpp"
#include "step_twins.hpp"

namespace fs = std::filesystem;
using namespace drycell::validation;

#ifndef DRYCELL_SOURCE_DIR
#define DRYCELL_SOURCE_DIR "."
#endif

int main(int argc, char** argv) {
  CLI::App app{"Run a DryCell validation profile and write its report"};
  std::string profile = "quick", build = "build", root = DRYCELL_SOURCE_DIR;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool no_figures = false;
  app.add_option("--profile", profile, "profile name (validation/profiles/<name>.toml) or path");
  app.add_option("--build", build, "build folder holding app/drycell");
  app.add_option("--root", root, "repository root");
  app.add_option("--jobs", jobs, "cases run at once");
  app.add_flag("--no-figures", no_figures, "write data and summary.md only");
  CLI11_PARSE(app, argc, argv);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const std::string pfile = fs::exists(profile) ? profile : root + "/validation/profiles/" + profile + ".toml";
    const Profile prof = load_profile(pfile, root, profile);
    const std::string& name = prof.name;
    const std::string& desc = prof.description;
    std::vector<CaseRun> runs;
    for (const auto& c : prof.cases) {
      CaseRun r;
      r.case_file = c;
      runs.push_back(r);
    }
    CheckConfig cfg;
    cfg.required = prof.required;
    cfg.judged_reading = prof.judged_reading;

    RunnerOptions ro;
    ro.drycell = build + "/app/drycell";
    ro.root = root;
    ro.runs_dir = root + "/runs/validation/" + name;
    ro.jobs = jobs;
    ro.lowest_state = prof.lowest_state;
    if (!fs::exists(ro.drycell)) throw drycell::CaseError{ro.drycell, "--build", "drycell program not found"};
    // Each step twin runs beside its case (the same runner, reuse and resume);
    // the checks take it as that case's noise (its health rows named as a
    // twin); the report's figures and result tables leave it out.
    const auto n_cases = static_cast<long>(runs.size());
    const std::vector<CaseRun> written = write_step_twins(prof, root, ro.runs_dir + "/" + kStepTwinCases);
    runs.insert(runs.end(), written.begin(), written.end());
    run_cases(runs, ro);
    std::vector<CaseRun> twins(runs.begin() + n_cases, runs.end());
    runs.resize(static_cast<size_t>(n_cases));
    adopt_primaries(twins, runs);
    // The accuracy-cost study the profile names (bench/accuracy/*.toml); its
    // runs live in runs/accuracy/<study>, shared with drycell-accuracy.
    std::string accuracy_md;
    std::vector<Figure> accuracy_figures;
    const std::string data_dir = root + "/reports/out/" + name + "/data";
    if (const auto& st = prof.accuracy_study) {
      const auto spec = drycell::accuracy::load_study(root + "/" + *st);
      drycell::accuracy::StudyOptions so;
      so.root = root, so.drycell = ro.drycell, so.jobs = jobs;
      so.runs_dir = root + "/runs/accuracy/" + spec.name;
      so.out_dir = data_dir;
      accuracy_figures = drycell::accuracy::write_study_tables(spec, drycell::accuracy::run_study(spec, so), data_dir);
      std::ifstream in(data_dir + "/accuracy_summary.md");
      accuracy_md.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }

    const Reference ref = load_reference(root + "/reference_data");
    std::vector<CaseRun> checked = runs;
    checked.insert(checked.end(), twins.begin(), twins.end());
    const auto checks = run_checks(checked, ref, cfg);
    ReportOptions rep;
    rep.root = root;
    rep.out_dir = root + "/reports/out/" + name;
    rep.profile = name;
    rep.description = desc;
    rep.accuracy_md = accuracy_md;
    rep.extra_figures = accuracy_figures;
    rep.ref = &ref;
    rep.judged_reading = cfg.judged_reading;
    rep.drycell = ro.drycell;
    rep.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_report_data(runs, checks, rep);
    int fig = 0;
    if (!no_figures) fig = make_figures(rep);
    int req_fail = 0, fails = 0;
    for (const auto& c : checks)
      if (c.verdict == Verdict::Fail) ++fails, req_fail += c.required ? 1 : 0;
    std::printf("validate: %zu checks, %d FAIL (%d required); report in %s (%.0f s)\n", checks.size(), fails, req_fail,
                rep.out_dir.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (fig != 0) std::fprintf(stderr, "validate: figures failed (make_report.sh exit %d)\n", fig);
    return req_fail || fig ? 1 : 0;
  } catch (const drycell::CaseError& e) {
    std::fprintf(stderr, "drycell-validate: %s\n", e.what().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "drycell-validate: %s\n", e.what());
    return 2;
  }
}
