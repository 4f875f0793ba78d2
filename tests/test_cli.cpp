// The drycell command line: --lowest-state runs the exact prefix of a sweep
// (what a validation profile's [cases] lowest_state asks for).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "case_text.hpp"
#include "helpers.hpp"
#include "io/run_folder.hpp"
#include "validation/runner.hpp"

namespace drycell {
namespace {
namespace fs = std::filesystem;

int run_cli(const std::string& args) {
  const std::string line = std::string("'") + DRYCELL_BINARY + "' " + args + " > /dev/null 2>&1";
  const int st = std::system(line.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

int csv_rows(const fs::path& p) {
  std::ifstream in(p);
  int n = -1;  // the header
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

TEST(Cli, LowestStateRunsOnlyTheUpperStates) {
  const fs::path dir = test::fresh_temp_dir("cli_lowest");
  const std::string c = test::source_path("cases/turgor/single_cell/apple_x03_turgor_coarse.toml");  // states [1.0, 0.3]
  EXPECT_EQ(run_cli("run '" + c + "' --quiet --threads 1 --lowest-state 0.5 --out '" + (dir / "a").string() + "'"), 0);
  EXPECT_EQ(csv_rows(dir / "a" / "sweep.csv"), 1);
  EXPECT_TRUE(fs::exists(dir / "a" / "state_1.00" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "a" / "state_0.30"));
  // Out of range: refused before any run folder is made.
  EXPECT_NE(run_cli("run '" + c + "' --quiet --lowest-state 0 --out '" + (dir / "b").string() + "'"), 0);
  EXPECT_FALSE(fs::exists(dir / "b"));
  fs::remove_all(dir);
}

// A profile's [cases] lowest_state reaches the run through the runner: the
// sweep stops there, the expected state count follows, and a run made with
// another lowest state is not reused.
TEST(Cli, RunnerPassesTheLowestStateAndKeysReuseOnIt) {
  const fs::path dir = test::fresh_temp_dir("runner_lowest");
  validation::RunnerOptions ro;
  ro.drycell = DRYCELL_BINARY;
  ro.root = DRYCELL_SOURCE_DIR;
  ro.runs_dir = dir.string();
  ro.lowest_state = 0.5;
  auto run = [&] {
    std::vector<validation::CaseRun> runs(1);
    runs[0].case_file = "cases/turgor/single_cell/apple_x03_turgor_coarse.toml";  // states [1.0, 0.3]
    validation::run_cases(runs, ro);
    return runs[0];
  };
  const auto a = run();
  EXPECT_EQ(a.expected_states, 1);
  ASSERT_EQ(a.states.size(), 1u);
  EXPECT_FALSE(a.reused);
  EXPECT_TRUE(run().reused);  // same inputs: reused
  ro.lowest_state = 0;
  const auto b = run();
  EXPECT_FALSE(b.reused);
  EXPECT_EQ(b.expected_states, 2);
  EXPECT_EQ(b.states.size(), 2u);
  fs::remove_all(dir);
}


// An interrupted run (a profile stopped, a Slurm task past its time limit)
// continues from its checkpoint when its folder was started with the same
// key, and starts over in an empty folder when not. A stand-in program makes
// the interruption: without --resume it leaves a checkpoint and exits 3 (a
// killed run); with --resume it records that and runs the real drycell.
TEST(Cli, RunnerContinuesAnInterruptedRunFromItsCheckpoint) {
  const fs::path dir = test::fresh_temp_dir("runner_resume");
  fs::create_directories(dir);
  const fs::path calls = dir / "calls.txt";
  const fs::path stand_in = dir / "drycell_stand_in.sh";
  std::ofstream(stand_in) << "#!/bin/bash\n"
                          << "echo \"$*\" >> '" << calls.string() << "'\n"
                          << "out=; prev=; for a in \"$@\"; do [ \"$prev\" = --out ] && out=$a; prev=$a; done\n"
                          << "case \" $* \" in *' --resume '*) ;; *) touch \"$out/checkpoint.bin\"; "
                          << "echo first > \"$out/first_run.txt\"; exit 3;; esac\n"
                          << "args=(); for a in \"$@\"; do [ \"$a\" = --resume ] || args+=(\"$a\"); done\n"
                          << "rm -f \"$out/checkpoint.bin\"\n"
                          << "exec '" << DRYCELL_BINARY << "' \"${args[@]}\"\n";
  fs::permissions(stand_in, fs::perms::owner_all);
  validation::RunnerOptions ro;
  ro.drycell = stand_in.string();
  ro.root = DRYCELL_SOURCE_DIR;
  ro.runs_dir = (dir / "runs").string();
  ro.lowest_state = 0.5;
  ro.keep_going = true;
  auto run = [&] {
    std::vector<validation::CaseRun> runs(1);
    runs[0].case_file = "cases/turgor/single_cell/apple_x03_turgor_coarse.toml";
    validation::run_cases(runs, ro);
    return runs[0];
  };
  const auto killed = run();
  EXPECT_EQ(killed.exit_code, 3);
  EXPECT_FALSE(killed.resumed);
  const fs::path folder = fs::path(killed.folder);
  ASSERT_TRUE(fs::exists(folder / validation::kPartialKeyFile));

  const auto continued = run();
  EXPECT_TRUE(continued.resumed);
  EXPECT_EQ(continued.exit_code, 0);
  EXPECT_EQ(continued.states.size(), 1u);
  EXPECT_TRUE(fs::exists(folder / "first_run.txt"));  // the folder was kept, not emptied
  EXPECT_NE(test::read_text(calls).find("--resume"), std::string::npos);
  EXPECT_FALSE(fs::exists(folder / validation::kPartialKeyFile));  // finished: input.key alone
  EXPECT_TRUE(run().reused);

  // A checkpoint left by a run of other inputs is not continued.
  std::ofstream(folder / "checkpoint.bin") << "x";
  std::ofstream(folder / validation::kPartialKeyFile) << "another key";
  std::ofstream(folder / "input.key") << "another key";
  const auto restarted = run();
  EXPECT_FALSE(restarted.resumed);
  EXPECT_EQ(restarted.exit_code, 3);
  std::string last;
  {
    std::ifstream in(calls);
    for (std::string line; std::getline(in, line);) last = line;
  }
  EXPECT_EQ(last.find("--resume"), std::string::npos) << last;
  EXPECT_FALSE(fs::exists(folder / "input.key"));  // the folder was emptied: the stale key is gone

  // A folder another drycell is writing (its lock held) is not touched: its
  // log and keys stay as they are, and the case is reported not run (exit 2).
  fs::remove(folder / "checkpoint.bin");
  std::ofstream(folder / "log.txt") << "the other run's log\n";
  const std::string partial_before = test::read_text(folder / validation::kPartialKeyFile);
  {
    RunFolderLock other(folder.string());
    const auto refused = run();
    EXPECT_EQ(refused.exit_code, 2);
  }
  EXPECT_EQ(test::read_text(folder / "log.txt"), "the other run's log\n");
  EXPECT_EQ(test::read_text(folder / validation::kPartialKeyFile), partial_before);
  fs::remove_all(dir);
}

// The coarse apple cell (states 1.0, 0.3) as DIR/cases/NAME, its material
// named by absolute path, and a runner whose root is DIR.
void write_cell_case(const fs::path& dir, const std::string& name) {
  fs::create_directories(dir / "cases");
  test::write_text(dir / "cases" / name,
                   test::edit(test::read_text(test::source_path("cases/turgor/single_cell/apple_x03_turgor_coarse.toml")),
                              "\"../../materials/apple.toml\"",
                              "\"" + test::source_path("cases/materials/apple.toml") + "\""));
}

validation::RunnerOptions runner_rooted_at(const fs::path& dir) {
  validation::RunnerOptions ro;
  ro.drycell = DRYCELL_BINARY;
  ro.root = dir.string();
  ro.runs_dir = (dir / "runs").string();
  return ro;
}

// Two case files of one [case] name would share one run folder (one worker
// would empty it under the other): refused before anything runs.
TEST(Cli, RunnerRefusesTwoCasesOfOneName) {
  const fs::path dir = test::fresh_temp_dir("runner_same_name");
  write_cell_case(dir, "a.toml");
  write_cell_case(dir, "b.toml");
  const validation::RunnerOptions ro = runner_rooted_at(dir);
  std::vector<validation::CaseRun> runs(2);
  runs[0].case_file = "cases/a.toml";
  runs[1].case_file = "cases/b.toml";
  try {
    validation::run_cases(runs, ro);
    ADD_FAILURE() << "two cases of one name were run";
  } catch (const CaseError& e) {
    EXPECT_NE(e.what().find("b.toml: case.name: 'apple_x03_turgor_coarse' is also the name of cases/a.toml"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "runs"));
  fs::remove_all(dir);
}

// A worker decides how to start a case under the folder's lock, just before
// it runs: a second runner that finished the case after this one first looked
// (two profiles side by side) leaves results this one takes, not re-runs.
TEST(Cli, RunnerStartsAFolderByWhatItHoldsNow) {
  const fs::path dir = test::fresh_temp_dir("runner_folder_start");
  fs::create_directories(dir);
  const std::string f = dir.string();
  // Finished by this key: reused, nothing touched.
  test::write_text(dir / "sweep.csv", "x\n");
  test::write_text(dir / "input.key", "key A");
  EXPECT_EQ(validation::start_run_folder(f, "key A"), validation::FolderStart::Reuse);
  EXPECT_EQ(test::read_text(dir / "input.key"), "key A");
  EXPECT_FALSE(fs::exists(dir / validation::kPartialKeyFile));
  // Finished by other inputs: started afresh, the old key gone, the new one partial.
  EXPECT_EQ(validation::start_run_folder(f, "key B"), validation::FolderStart::Fresh);
  EXPECT_FALSE(fs::exists(dir / "input.key"));
  EXPECT_EQ(test::read_text(dir / validation::kPartialKeyFile), "key B");
  // Interrupted with a checkpoint under this key: continued; under another: afresh.
  test::write_text(dir / "checkpoint.bin", "c");
  EXPECT_EQ(validation::start_run_folder(f, "key B"), validation::FolderStart::Resume);
  EXPECT_EQ(validation::start_run_folder(f, "key C"), validation::FolderStart::Fresh);
  EXPECT_EQ(test::read_text(dir / validation::kPartialKeyFile), "key C");
  fs::remove_all(dir);
}

// A deeper profile goes on from a shallower one's sweep of the same case
// (`make validate` runs the library to 0.3, PROFILE=stability to 0.01): the
// quick run's results and its checkpoint at the first state it left out are
// copied in, and the result is the one sweep's, bit for bit but the wall time.
TEST(Cli, RunnerContinuesAShallowerProfilesSweep) {
  const fs::path dir = test::fresh_temp_dir("runner_shallower");
  write_cell_case(dir, "a.toml");
  // A cut-short sweep leaves its checkpoint only with checkpoint_interval > 0.
  test::write_text(dir / "cases/a.toml", test::edit(test::read_text(dir / "cases/a.toml"), "[run]\n",
                                                    "[run]\ncheckpoint_interval = 1000000\n"));
  validation::RunnerOptions ro = runner_rooted_at(dir);
  auto run = [&](const fs::path& runs_dir, double lowest) {
    ro.runs_dir = runs_dir.string();
    ro.lowest_state = lowest;
    std::vector<validation::CaseRun> runs(1);
    runs[0].case_file = "cases/a.toml";
    validation::run_cases(runs, ro);
    EXPECT_EQ(runs[0].exit_code, 0);
    return runs[0];
  };
  const std::string name = "apple_x03_turgor_coarse";
  const fs::path shallow = dir / "runs/shallow" / name, deep = dir / "runs/deep" / name, alone = dir / "alone/runs" / name;
  EXPECT_EQ(run(dir / "runs/shallow", 0.5).states.size(), 1u);
  ASSERT_TRUE(fs::exists(shallow / "checkpoint.bin"));
  const std::string donor_key = test::read_text(shallow / "input.key");
  const std::string donor_checkpoint = test::read_text(shallow / "checkpoint.bin");

  const validation::CaseRun d = run(dir / "runs/deep", 0);
  EXPECT_TRUE(d.resumed);
  EXPECT_EQ(d.states.size(), 2u);
  EXPECT_EQ(test::read_text(shallow / "input.key"), donor_key);  // the donor is left as it was
  EXPECT_EQ(test::read_text(shallow / "checkpoint.bin"), donor_checkpoint);
  EXPECT_FALSE(fs::exists(deep / "checkpoint.bin"));  // the deep sweep finished

  const validation::CaseRun a = run(dir / "alone/runs", 0);  // nothing beside it: one sweep
  EXPECT_FALSE(a.resumed);
  EXPECT_EQ(test::sweep_without_wall_time(deep / "sweep.csv"), test::sweep_without_wall_time(alone / "sweep.csv"));
  EXPECT_EQ(test::read_text(deep / "state_0.30/cells.csv"), test::read_text(alone / "state_0.30/cells.csv"));

  // Only a sweep cut short above this run's lowest state, of the same inputs, continues.
  EXPECT_TRUE(validation::continues_sweep("k lowest_state 0.300000", "k"));
  EXPECT_TRUE(validation::continues_sweep("k lowest_state 0.300000", "k lowest_state 0.100000"));
  EXPECT_FALSE(validation::continues_sweep("k lowest_state 0.100000", "k lowest_state 0.300000"));
  EXPECT_FALSE(validation::continues_sweep("k lowest_state 0.300000", "k lowest_state 0.300000"));
  EXPECT_FALSE(validation::continues_sweep("k", "k lowest_state 0.100000"));
  EXPECT_FALSE(validation::continues_sweep("j lowest_state 0.300000", "k"));
  fs::remove_all(dir);
}

// A folder name with a single quote in it (it's) runs like any other: the
// runner quotes every word it hands the shell.
TEST(Cli, RunnerRunsFromAPathWithAQuote) {
  const fs::path dir = test::fresh_temp_dir("runner it's quoted");
  write_cell_case(dir, "a.toml");
  validation::RunnerOptions ro = runner_rooted_at(dir);
  ro.lowest_state = 0.5;
  std::vector<validation::CaseRun> runs(1);
  runs[0].case_file = "cases/a.toml";
  validation::run_cases(runs, ro);
  EXPECT_EQ(runs[0].exit_code, 0);
  EXPECT_EQ(runs[0].states.size(), 1u);
  EXPECT_EQ(validation::shell_quote("it's"), "'it'\\''s'");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace drycell
