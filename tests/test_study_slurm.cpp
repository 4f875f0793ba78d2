// The study engines end to end: studies/smoke.toml through the local engine
// (the parallel runner) and through the slurm engine (real sbatch job
// arrays), in two study folders. Every run's sweep.csv (without its wall-time
// column), every state's cells.csv and the report tables must be byte for
// byte the same; every array task COMPLETED; a second submit after one run
// lost its results submits that run only. Needs a Slurm cluster (sinfo
// answers; scripts/local-slurm.sh start): without one the test is SKIPPED.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"

namespace {
namespace fs = std::filesystem;

const fs::path kBase = fs::path(DRYCELL_BUILD_DIR) / "tests/study_slurm";

int study(const std::string& engine, const std::string& folder) {
  const std::string cmd = std::string("'") + DRYCELL_STUDY_BINARY + "' '" + DRYCELL_SOURCE_DIR +
                          "/studies/smoke.toml' --engine " + engine + " --out '" + (kBase / folder).string() +
                          "' --build '" + DRYCELL_BUILD_DIR + "' --jobs 2 --no-figures > '" +
                          (kBase / (folder + ".log")).string() + "' 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

std::vector<std::vector<std::string>> csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(drycell::read_file(p.string()));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
    rows.push_back(f);
  }
  return rows;
}

// The file without the named columns (wall time differs from run to run).
std::string without(const fs::path& p, const std::vector<std::string>& drop) {
  const auto rows = csv(p);
  std::vector<bool> keep;
  for (const auto& h : rows.at(0)) keep.push_back(std::find(drop.begin(), drop.end(), h) == drop.end());
  std::string out;
  for (const auto& r : rows) {
    for (size_t k = 0; k < r.size(); ++k)
      if (k >= keep.size() || keep[k]) out += r[k] + ",";
    out += "\n";
  }
  return out;
}

std::vector<std::string> run_names(const fs::path& plan_csv) {
  std::vector<std::string> names;
  const auto rows = csv(plan_csv);
  for (size_t k = 1; k < rows.size(); ++k) names.push_back(rows[k].at(0));
  return names;
}

void expect_same_results(const std::vector<std::string>& names) {
  for (const auto& n : names) {
    const fs::path a = kBase / "local/runs" / n, b = kBase / "slurm/runs" / n;
    ASSERT_TRUE(fs::exists(b / "sweep.csv")) << n;
    EXPECT_EQ(without(a / "sweep.csv", {"wall_time_s"}), without(b / "sweep.csv", {"wall_time_s"})) << n;
    for (const auto& e : fs::directory_iterator(a)) {
      if (!e.is_directory() || !fs::exists(e.path() / "cells.csv")) continue;
      EXPECT_EQ(drycell::read_file((e.path() / "cells.csv").string()),
                drycell::read_file((b / e.path().filename() / "cells.csv").string()))
          << n << " " << e.path().filename();
    }
  }
  for (const char* f : {"plan.csv", "report/ensemble.csv", "report/claims.csv", "report/sensitivity.csv"})
    EXPECT_EQ(drycell::read_file((kBase / "local" / f).string()), drycell::read_file((kBase / "slurm" / f).string())) << f;
}

TEST(StudySlurm, SmokeMatchesLocal) {
  if (std::system("sinfo -h > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "no Slurm cluster answers (sinfo); start one with scripts/local-slurm.sh start";
  fs::remove_all(kBase);
  fs::create_directories(kBase);
  ASSERT_EQ(study("local", "local"), 0) << drycell::read_file((kBase / "local.log").string());
  ASSERT_EQ(study("slurm", "slurm"), 0) << drycell::read_file((kBase / "slurm.log").string());
  const auto names = run_names(kBase / "local/plan.csv");
  ASSERT_EQ(names.size(), 4u);
  expect_same_results(names);

  // Every run was one array task, and Slurm says each COMPLETED.
  auto jobs = csv(kBase / "slurm/slurm/jobs.csv");
  ASSERT_EQ(jobs.size(), names.size() + 1);
  for (size_t k = 1; k < jobs.size(); ++k) {
    EXPECT_EQ(jobs[k].at(0), "1");         // submission
    EXPECT_EQ(jobs[k].at(1), jobs[1][1]);  // one array
    EXPECT_EQ(jobs[k].at(7), "COMPLETED") << jobs[k].at(3);
    EXPECT_EQ(jobs[k].at(8), "0") << jobs[k].at(3);  // drycell's exit: every state at equilibrium
  }

  // A run that lost its results (as after a failed task) is the only one submitted again.
  fs::remove(kBase / "slurm/runs" / names[2] / "input.key");
  ASSERT_EQ(study("slurm", "slurm"), 0) << drycell::read_file((kBase / "slurm.log").string());
  jobs = csv(kBase / "slurm/slurm/jobs.csv");
  ASSERT_EQ(jobs.size(), names.size() + 2);
  EXPECT_EQ(jobs.back().at(0), "2");
  EXPECT_EQ(jobs.back().at(3), names[2]);
  EXPECT_EQ(jobs.back().at(7), "COMPLETED");
  EXPECT_NE(jobs.back().at(1), jobs[1][1]);
  expect_same_results(names);

  // Nothing missing: nothing submitted.
  ASSERT_EQ(study("slurm", "slurm"), 0);
  EXPECT_EQ(csv(kBase / "slurm/slurm/jobs.csv").size(), names.size() + 2);
}

}  // namespace
