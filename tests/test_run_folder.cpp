// A run folder is owned by one run (issue 16): a second run into a folder in
// use is refused; a run killed with -9 leaves no stale lock; a fresh run
// clears what an earlier run left. Checkpoints carry a checksum: one flipped
// byte in the particle data and the resume is refused, naming the file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "case_text.hpp"
#include "helpers.hpp"
#include "io/run_folder.hpp"
#include <nlohmann/json.hpp>

namespace drycell {
namespace {
namespace fs = std::filesystem;
using test::set_line;

struct Cli {
  int status = -1;
  std::string err;
};

Cli drycell(const std::string& args, const fs::path& err_file) {
  const std::string line =
      std::string("'") + DRYCELL_BINARY + "' " + args + " > /dev/null 2> '" + err_file.string() + "'";
  const int st = std::system(line.c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : 128, test::read_text(err_file)};
}

int lines(const std::string& t) { return static_cast<int>(std::count(t.begin(), t.end(), '\n')); }

class RunFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("drycell_run_folder_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "materials");
    fs::create_directories(dir_ / "cases");
    test::write_text(dir_ / "materials" / "apple.toml", test::read_text(test::source_path("cases/materials/apple.toml")));
    // Fresh then X/X0 = 0.6 with criteria loose enough that both states end
    // within a few thousand steps (as test Checkpoint's small sweep).
    base_ = test::turgor_case_text(test::source_path("cases/turgor/single_cell/apple_x06_turgor_coarse.toml"));
    for (const auto& [key, line] : std::vector<std::pair<std::string, std::string>>{
             {"max_steps", "max_steps = 3000"}, {"window", "window = 2e-6"}, {"windows", "windows = 1"},
             {"pressure_tol", "pressure_tol = 1.0"}, {"mass_tol", "mass_tol = 1.0"}, {"area_tol", "area_tol = 1.0"},
             {"speed_tol", "speed_tol = 100.0"}})
      base_ = set_line(base_, key, line);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_case(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / "cases" / name;
    test::write_text(p, text);
    return p;
  }
  std::string run_args(const fs::path& c, const fs::path& out, const std::string& extra = "") {
    return "run '" + c.string() + "' --quiet --threads 1 --out '" + out.string() + "'" + extra;
  }

  fs::path dir_;
  std::string base_;
};

TEST_F(RunFolder, ASecondRunIntoAFolderInUseIsRefused) {
  const fs::path c = write_case("short.toml", base_), out = dir_ / "out";
  fs::create_directories(out);
  {
    const RunFolderLock held(out.string());  // another run, as far as drycell can tell
    const Cli r = drycell(run_args(c, out), dir_ / "err.txt");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(out.string() + ": another drycell run (pid " + std::to_string(getpid()) + ")"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out / "sweep.csv")) << "the refused run wrote results";
  }
  // Released: the same run goes ahead (exit 1: the dried state ends by max_steps).
  const Cli r = drycell(run_args(c, out), dir_ / "err.txt");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(fs::exists(out / "state_1.00" / "summary.json"));
  // Each state says what it cost beside the loader's estimate: its lists'
  // entries and the process's peak memory (a few MiB at least: the program).
  for (const char* st : {"state_1.00", "state_0.60"}) {
    const auto j = nlohmann::json::parse(test::read_text(out / st / "summary.json"));
    const auto& m = j.at("memory");
    EXPECT_GT(m.at("neighbour_list_entries").get<long>(), 0) << st;
    EXPECT_GT(m.at("estimated_neighbour_entries").get<double>(), 0) << st;
    EXPECT_GT(m.at("estimated_MiB").get<double>(), 0) << st;
    EXPECT_GT(m.at("peak_rss_MiB").get<double>(), 1.0) << st;
  }
}

// `--lowest-state` above the case's lowest leaves the checkpoint at the next
// state's start and says how to go on; `--resume` with the case's states runs
// the rest (test Checkpoint.ASweepCutShortGoesOnAsOne: as one sweep, bit for bit).
TEST_F(RunFolder, ACutShortSweepLeavesItsNextStart) {
  const fs::path c = write_case("cut.toml", set_line(base_, "max_steps", "max_steps = 3000\ncheckpoint_interval = 500"));
  const fs::path out = dir_ / "out";
  const std::string line = std::string("'") + DRYCELL_BINARY + "' run '" + c.string() + "' --threads 1 --out '" +
                           out.string() + "' --lowest-state 1 2> /dev/null";
  FILE* pipe = popen(line.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string said;
  for (char buf[512]; std::fgets(buf, sizeof buf, pipe);) said += buf;
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 0) << said;
  EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
  EXPECT_NE(said.find("checkpoint.bin is at the start of X/X0=0.60"), std::string::npos) << said;
  // The same states again: nothing left to run, one line naming the file.
  Cli again = drycell(run_args(c, out, " --lowest-state 1 --resume"), dir_ / "err.txt");
  EXPECT_EQ(again.status, 2) << again.err;
  EXPECT_EQ(lines(again.err), 1) << again.err;
  EXPECT_NE(again.err.find("a lower --lowest-state continues it"), std::string::npos) << again.err;
  // Every state: the dried one runs (exit 1: it ends by max_steps), the checkpoint goes.
  Cli rest = drycell(run_args(c, out, " --resume"), dir_ / "err.txt");
  EXPECT_EQ(rest.status, 1) << rest.err;
  EXPECT_TRUE(fs::exists(out / "state_0.60" / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "checkpoint.bin"));
}

TEST_F(RunFolder, KillNineLeavesNoStaleLock) {
  // A run that takes many seconds, killed while it holds the lock.
  std::string never = set_line(base_, "max_steps", "max_steps = 100000000");
  never = set_line(set_line(never, "max_time", "max_time = 1.0"), "pressure_tol", "pressure_tol = 1e-12");
  const fs::path slow = write_case("slow.toml", never);
  const fs::path out = dir_ / "out", pid_file = dir_ / "pid";
  const std::string bg = std::string("'") + DRYCELL_BINARY + "' " + run_args(slow, out) + " > /dev/null 2>&1 & echo $! > '" +
                         pid_file.string() + "'";
  ASSERT_EQ(std::system(bg.c_str()), 0);
  const std::string pid = test::read_text(pid_file).substr(0, test::read_text(pid_file).find('\n'));
  // The lock file holds the owner's pid once the lock is taken.
  bool held = false;
  for (int k = 0; k < 600 && !held; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    held = fs::exists(out / ".lock") && test::read_text(out / ".lock") == pid + "\n";
  }
  ASSERT_TRUE(held) << "the background run never took the lock";
  {
    // While it runs, a second run is refused.
    const Cli r = drycell(run_args(write_case("short.toml", base_), out), dir_ / "err.txt");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("another drycell run (pid " + pid + ")"), std::string::npos) << r.err;
  }
  ASSERT_EQ(std::system(("kill -9 " + pid).c_str()), 0);
  for (int k = 0; k < 200 && std::system(("kill -0 " + pid + " 2>/dev/null").c_str()) == 0; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  // The lock file is still there; its lock died with the process.
  EXPECT_TRUE(fs::exists(out / ".lock"));
  const Cli r = drycell(run_args(write_case("short.toml", base_), out), dir_ / "err.txt");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(fs::exists(out / "state_1.00" / "summary.json"));
}

// Decision (docs/case-files.md): a fresh run clears the earlier run's results
// rather than refusing, so re-running a case into its folder just works, and
// nothing of the earlier run can be read as part of the new one.
TEST_F(RunFolder, AFreshRunClearsTheEarlierRunsResults) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(drycell(run_args(write_case("two.toml", base_), out), dir_ / "err.txt").status, 1);
  ASSERT_TRUE(fs::exists(out / "state_0.60"));
  test::write_text(out / "checkpoint.bin", "stale");
  test::write_text(out / "notes.txt", "the user's own file");
  const fs::path one = write_case("one.toml", set_line(base_, "states", "states = [1.0]"));
  const Cli r = drycell(run_args(one, out), dir_ / "err.txt");
  EXPECT_EQ(r.status, 0) << r.err;  // the fresh state reaches equilibrium
  EXPECT_TRUE(fs::exists(out / "state_1.00" / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "state_0.60")) << "the earlier run's dried state is still there";
  EXPECT_FALSE(fs::exists(out / "checkpoint.bin"));
  EXPECT_EQ(lines(test::read_text(out / "sweep.csv")), 2) << "header and the one state";
  EXPECT_EQ(test::read_text(out / "notes.txt"), "the user's own file") << "only run results are cleared";
}

// A checkpoint of this sweep, written by the library as a run would.
class CheckpointFile : public RunFolder {
 protected:
  fs::path checkpointed_run(const fs::path& out) {
    case_ = write_case("ck.toml", set_line(base_, "sample_interval", "sample_interval = 100\ncheckpoint_interval = 200"));
    RunOptions o;
    o.out_dir = out.string();
    o.stop_after_checkpoints = 1;
    EXPECT_THROW(run_scene(load_scene(case_.string()), o), SweepInterrupted);
    EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
    return out / "checkpoint.bin";
  }
  fs::path case_;
};

TEST_F(CheckpointFile, OneFlippedByteInTheParticlesIsRefused) {
  const fs::path out = dir_ / "out", good = dir_ / "good";
  const fs::path ck = checkpointed_run(out);
  fs::copy(out, good, fs::copy_options::recursive);
  // The middle of the file is particle data: the checkpoint is mostly the
  // particle arrays of the state being run.
  std::string bytes = test::read_text(ck);
  bytes[bytes.size() / 2] ^= 0x01;
  test::write_text(ck, bytes);
  const Cli bad = drycell(run_args(case_, out, " --resume"), dir_ / "err.txt");
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find(ck.string() + ": checksum mismatch"), std::string::npos) << bad.err;
  // The unflipped copy resumes and finishes (exit 1: the dried state ends by max_steps).
  const Cli ok = drycell(run_args(case_, good, " --resume"), dir_ / "err.txt");
  EXPECT_EQ(ok.status, 1) << ok.err;
  EXPECT_TRUE(fs::exists(good / "state_1.00" / "summary.json"));
}

TEST_F(CheckpointFile, ADirectoryInItsPlaceIsNamed) {
  const fs::path out = dir_ / "out";
  const fs::path ck = checkpointed_run(out);
  fs::remove(ck);
  fs::create_directories(ck / "inside");
  const Cli r = drycell(run_args(case_, out, " --resume"), dir_ / "err.txt");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(ck.string() + ": is a directory"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace drycell
