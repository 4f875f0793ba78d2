// drycell-validate: run a validation profile (quick by default), judge the
// results against the literature and the paper's claims, write the report.
//   drycell-validate --profile quick --build build
// Exit: 0 every required check passed; 1 a required check failed;
// 2 bad input (profile, case or reference file).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <toml++/toml.h>

#include <fstream>
#include <iterator>

#include "validation/accuracy/accuracy_study.hpp"
#include "checks.hpp"
#include "io/scene.hpp"
#include "report_data.hpp"
#include "runner.hpp"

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
    if (!fs::exists(pfile)) throw drycell::CaseError{pfile, "profile", "file not found"};
    toml::table t;
    try {
      t = toml::parse_file(pfile);
    } catch (const toml::parse_error& e) {
      throw drycell::CaseError{pfile, "line " + std::to_string(e.source().begin.line), std::string(e.description())};
    }
    const std::string name = t["profile"]["name"].value_or(std::string(profile));
    const std::string desc = t["profile"]["description"].value_or(std::string());
    std::vector<CaseRun> runs;
    const toml::array* list = t["cases"]["list"].as_array();
    if (!list || list->empty()) throw drycell::CaseError{pfile, "cases.list", "missing or empty"};
    for (const auto& e : *list) {
      if (!e.is_string()) throw drycell::CaseError{pfile, "cases.list", "entries must be case file paths"};
      CaseRun r;
      r.case_file = *e.value<std::string>();
      runs.push_back(r);
    }
    CheckConfig cfg;
    if (const toml::array* req = t["checks"]["required"].as_array())
      for (const auto& e : *req) cfg.required.insert(e.value_or(std::string()));
    if (const toml::node* jr = t["checks"]["judged_reading"].node()) {
      const auto v = jr->value<std::string>();
      if (!v || (*v != "turgor_controlled" && *v != "prescribed_moisture"))
        throw drycell::CaseError{pfile, "checks.judged_reading",
                                 "must be \"turgor_controlled\" or \"prescribed_moisture\""};
      cfg.judged_reading = *v;
    }

    RunnerOptions ro;
    ro.drycell = build + "/app/drycell";
    ro.root = root;
    ro.runs_dir = root + "/runs/validation/" + name;
    ro.jobs = jobs;
    if (const toml::node* lo = t["cases"]["lowest_state"].node()) {
      const auto v = lo->value<double>();
      if (!v || !(*v > 0 && *v <= 1)) throw drycell::CaseError{pfile, "cases.lowest_state", "must be a number in (0, 1]"};
      ro.lowest_state = *v;
    }
    if (!fs::exists(ro.drycell)) throw drycell::CaseError{ro.drycell, "--build", "drycell program not found"};
    run_cases(runs, ro);
    // The accuracy-cost study the profile names (bench/accuracy/*.toml); its
    // runs live in runs/accuracy/<study>, shared with drycell-accuracy.
    std::string accuracy_md;
    std::vector<Figure> accuracy_figures;
    const std::string data_dir = root + "/reports/out/" + name + "/data";
    if (auto st = t["accuracy"]["study"].value<std::string>()) {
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
    const auto checks = run_checks(runs, ref, cfg);
    ReportOptions rep;
    rep.root = root;
    rep.out_dir = root + "/reports/out/" + name;
    rep.profile = name;
    rep.description = desc;
    rep.accuracy_md = accuracy_md;
    rep.extra_figures = accuracy_figures;
    rep.ref = &ref;
    rep.judged_reading = cfg.judged_reading;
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
