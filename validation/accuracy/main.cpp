// drycell-accuracy: run an accuracy-cost study (bench/accuracy/*.toml) and
// write its tables.
//   drycell-accuracy --study bench/accuracy/quick.toml [--build build] [--out DIR] [--jobs N]
// Exit: 0 done; 2 bad input (the message names file, key and reason).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "accuracy_study.hpp"
#include "io/scene.hpp"

#ifndef DRYCELL_SOURCE_DIR
#define DRYCELL_SOURCE_DIR "."
#endif

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  CLI::App app{"Run a DryCell accuracy-cost study"};
  std::string study = "bench/accuracy/quick.toml", build = "build", root = DRYCELL_SOURCE_DIR, out;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  app.add_option("--study", study, "study file");
  app.add_option("--build", build, "build folder holding app/drycell");
  app.add_option("--root", root, "repository root");
  app.add_option("--out", out, "table folder (default reports/out/accuracy/<study name>)");
  app.add_option("--jobs", jobs, "runs at once");
  CLI11_PARSE(app, argc, argv);
  try {
    using namespace drycell::accuracy;
    const std::string path = fs::exists(study) ? study : root + "/" + study;
    const StudySpec spec = load_study(path);
    StudyOptions o;
    o.root = root, o.drycell = build + "/app/drycell", o.jobs = jobs;
    o.runs_dir = root + "/runs/accuracy/" + spec.name;
    o.out_dir = out.empty() ? root + "/reports/out/accuracy/" + spec.name : out;
    const auto vs = run_study(spec, o);
    write_study_tables(spec, vs, o.out_dir);
    std::printf("accuracy study %s: %zu runs, tables in %s\n", spec.name.c_str(), vs.size(), o.out_dir.c_str());
    return 0;
  } catch (const drycell::CaseError& e) {
    std::fprintf(stderr, "drycell-accuracy: %s\n", e.what().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "drycell-accuracy: %s\n", e.what());
    return 2;
  }
}
