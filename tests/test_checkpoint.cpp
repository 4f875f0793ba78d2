// Checkpoint and restart (issue 6): a sweep stopped after a checkpoint and
// resumed with RunOptions::resume gives the same results, bit for bit, as the
// sweep run without a stop: the same sweep table (wall times aside), time
// series and final particles, whether the stop fell in the fresh state or in
// a dried one (which needs the fresh reference restored).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "helpers.hpp"
#include "driver/run.hpp"
#include "io/checkpoint.hpp"
#include "io/provenance.hpp"

namespace drycell {
namespace {
namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream o;
  o << f.rdbuf();
  return o.str();
}

// A single coarse apple cell, fresh then X/X0 = 0.6, with criteria loose
// enough that both states end within a few thousand steps.
Scene small_sweep() {
  Scene sc = load_scene(test::source_path("cases/turgor/single_cell/apple_x06_turgor_coarse.toml"));
  sc.states = {1.0, 0.6};
  sc.stop_on_failure = false;
  sc.run.eq.window = 2e-6;
  sc.run.eq.windows = 1;
  sc.run.eq.pressure_tol = 1.0;
  sc.run.eq.mass_tol = 1.0;
  sc.run.eq.area_tol = 1.0;
  sc.run.eq.speed_tol = 100.0;
  sc.run.max_steps = 3000;
  sc.run.checkpoint_interval = 700;
  sc.run.sample_interval = 100;
  return sc;
}

// A state summary's "neighbour_list_builds".
long neighbour_builds(const fs::path& summary) {
  const std::string t = read(summary), key = "\"neighbour_list_builds\":";
  const size_t at = t.find(key);
  EXPECT_NE(at, std::string::npos) << summary;
  return at == std::string::npos ? -1 : std::stol(t.substr(at + key.size()));
}

// The sweep stopped after `stops` checkpoints and resumed gives the same
// results, bit for bit, as the sweep run without a stop.
// expect_waiting: the stop must fall in the dried state with a cell's water
// removal waiting on the adaptive ramp's density floor.
void expect_resume_equal(const Scene& sc, int stops, const std::string& tag, bool expect_waiting = false);

class Checkpoint : public ::testing::TestWithParam<int> {};

TEST_P(Checkpoint, ResumedEqualsUninterrupted) {
  expect_resume_equal(small_sweep(), GetParam(), std::to_string(GetParam()));
}

// The adaptive ramp (D32) carries each cell's X/X0 and wait from step to
// step: a dried state under prescribed moisture with a floor so close to
// rho0 that the removal waits from about X/X0 0.991 on (measured on this
// cell), stopped while it waits (checkpoint 4).
TEST(Checkpoint, ResumedAdaptiveRampEqualsUninterrupted) {
  Scene sc = small_sweep();
  sc.drying.reading = DryingReading::PrescribedMoisture;
  std::erase(sc.effects_dried, std::string("osmotic_mass_transfer"));
  sc.effects_dried.push_back("moisture_removal");
  sc.run.half_step_density = true;
  sc.drying.density_floor = 0.9999, sc.drying.wait_limit = 1.0;
  expect_resume_equal(sc, 4, "adaptive", true);
}

void expect_resume_equal(const Scene& sc, int stops, const std::string& tag, bool expect_waiting) {
  const fs::path root = test::fresh_temp_dir("drycell_ckpt_" + tag);
  const SweepResult a = test::run_scene_in(sc, root / "whole");
  ASSERT_EQ(a.states.size(), 2u);
  EXPECT_FALSE(fs::exists(root / "whole" / "checkpoint.bin")) << "a finished sweep leaves no checkpoint";

  RunOptions cut;
  cut.out_dir = (root / "cut").string();
  cut.stop_after_checkpoints = stops;
  EXPECT_THROW(run_scene(sc, cut), SweepInterrupted);
  ASSERT_TRUE(fs::exists(root / "cut" / "checkpoint.bin"));
  if (expect_waiting) {
    const SweepCheckpoint ck = read_checkpoint((root / "cut" / "checkpoint.bin").string(), sc, scene_start_state(sc));
    ASSERT_EQ(ck.sweep.state_index, 1) << "the stop must fall in the dried state";
    const auto [cell, wait] = longest_wait(ck.sweep.state);
    EXPECT_GT(wait, 0.0) << "no cell was waiting on the density floor when the sweep stopped";
    ::testing::Test::RecordProperty("waiting_cell", std::to_string(cell));
  }
  cut.stop_after_checkpoints = 0;
  cut.resume = true;
  const SweepResult b = run_scene(sc, cut);
  ASSERT_EQ(b.states.size(), 2u);

  // Where the stop fell: the state count finished before it.
  const long steps_fresh = a.states[0].result.steps;
  ::testing::Test::RecordProperty("stop_after_steps", std::to_string(stops * sc.run.checkpoint_interval));
  ::testing::Test::RecordProperty("fresh_state_steps", std::to_string(steps_fresh));
  EXPECT_EQ(test::sweep_without_wall_time(root / "whole" / "sweep.csv"), test::sweep_without_wall_time(root / "cut" / "sweep.csv"));
  for (const char* st : {"state_1.00", "state_0.60"}) {
    for (const char* f : {"timeseries.csv", "final.xyz", "cells.csv"})
      EXPECT_EQ(read(root / "whole" / st / f), read(root / "cut" / st / f)) << st << "/" << f;
    // The count goes on from the checkpoint (it once restarted from zero); the
    // resume rebuilds the lists once, which the uninterrupted run may not have.
    const long whole = neighbour_builds(root / "whole" / st / "summary.json");
    const long cut_builds = neighbour_builds(root / "cut" / st / "summary.json");
    EXPECT_GE(cut_builds, whole) << st;
    EXPECT_LE(cut_builds, whole + 1) << st;
    ::testing::Test::RecordProperty(std::string(st) + "_neighbour_builds",
                                    std::to_string(whole) + " / " + std::to_string(cut_builds));
  }
  fs::remove_all(root);
}

// A sweep cut short by --lowest-state (RunOptions::more_states) leaves a
// checkpoint at the next state's start; resumed with the case's lower states
// it goes on as one sweep, bit for bit: the paper tissues are run to 0.6
// first and on to 0.01 later without redoing hours.
TEST(Checkpoint, ASweepCutShortGoesOnAsOne) {
  Scene sc = small_sweep();
  sc.states = {1.0, 0.8, 0.6};
  const fs::path root = test::fresh_temp_dir("drycell_ckpt_extend");
  const SweepResult whole = test::run_scene_in(sc, root / "whole");
  ASSERT_EQ(whole.states.size(), 3u);

  Scene upper = sc;
  upper.states = {1.0, 0.8};
  RunOptions cut;
  cut.out_dir = (root / "cut").string();
  cut.more_states = true;
  EXPECT_EQ(run_scene(upper, cut).states.size(), 2u);
  ASSERT_TRUE(fs::exists(root / "cut" / "checkpoint.bin")) << "no checkpoint left to go on from";
  EXPECT_FALSE(fs::exists(root / "cut" / "state_0.60"));
  {
    const SweepCheckpoint ck = read_checkpoint((root / "cut" / "checkpoint.bin").string(), sc, scene_start_state(sc));
    EXPECT_TRUE(ck.sweep.at_state_start);
    EXPECT_EQ(ck.sweep.state_index, 2);
    EXPECT_EQ(ck.sweep.done.size(), 2u);
  }
  // With no state left to run, a resume says so (and leaves the checkpoint).
  cut.resume = true;
  try {
    run_scene(upper, cut);
    ADD_FAILURE() << "a resume with no state left to run went ahead";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a lower --lowest-state continues it"), std::string::npos) << e.what();
  }
  ASSERT_TRUE(fs::exists(root / "cut" / "checkpoint.bin"));

  cut.more_states = false;
  const SweepResult b = run_scene(sc, cut);
  ASSERT_EQ(b.states.size(), 3u);
  EXPECT_FALSE(fs::exists(root / "cut" / "checkpoint.bin")) << "a finished sweep leaves no checkpoint";
  EXPECT_EQ(test::sweep_without_wall_time(root / "whole" / "sweep.csv"), test::sweep_without_wall_time(root / "cut" / "sweep.csv"));
  for (const char* st : {"state_1.00", "state_0.80", "state_0.60"})
    for (const char* f : {"timeseries.csv", "final.xyz", "cells.csv"})
      EXPECT_EQ(read(root / "whole" / st / f), read(root / "cut" / st / f)) << st << "/" << f;
  fs::remove_all(root);
}

// A state's end is a checkpoint of its own (the next state's start), whatever
// the interval: stopped there, the sweep resumes without redoing the state it
// finished, and bit for bit as one sweep.
TEST(Checkpoint, AStateEndIsACheckpoint) {
  struct Recorder final : SweepObserver {
    std::vector<std::pair<int, bool>> at;  // state index, at its start
    void checkpoint(const SweepPosition& p) override { at.emplace_back(p.state_index, p.at_state_start); }
  } rec;
  const Scene sc = small_sweep();
  const SweepResult r = run_sweep(sweep_plan(sc), scene_start_state(sc), &rec);
  ASSERT_EQ(r.states.size(), 2u);
  const auto boundary = std::find(rec.at.begin(), rec.at.end(), std::make_pair(1, true));
  ASSERT_NE(boundary, rec.at.end()) << "no checkpoint at the dried state's start";
  EXPECT_EQ(std::count_if(rec.at.begin(), rec.at.end(), [](const auto& c) { return c.second; }), 1)
      << "one state start between two states, none after the last";
  const long before = std::count_if(rec.at.begin(), boundary, [](const auto& c) { return c.first == 0; });
  EXPECT_EQ(before, r.states[0].result.steps / sc.run.checkpoint_interval) << "the fresh state's interval checkpoints";
  expect_resume_equal(sc, static_cast<int>(boundary - rec.at.begin()) + 1, "state_end");
}

// Stop 1: inside the fresh state. Stop 4 (2800 steps): inside the dried state
// when the fresh one ends sooner (asserted, so the case really covers it).
INSTANTIATE_TEST_SUITE_P(StopPoints, Checkpoint, ::testing::Values(1, 4));

TEST(Checkpoint, StopPointsCoverBothStates) {
  const fs::path root = test::fresh_temp_dir("drycell_ckpt_probe");
  const SweepResult r = test::run_scene_in(small_sweep(), root);
  ASSERT_EQ(r.states.size(), 2u);
  EXPECT_GT(r.states[0].result.steps, 700) << "checkpoint 1 must fall inside the fresh state";
  EXPECT_LT(r.states[0].result.steps, 4 * 700) << "checkpoint 4 must fall inside the dried state";
  fs::remove_all(root);
}

// `[run] snapshot_interval = N` writes the particles every N steps of each
// state into state_<X>/snapshots/step_<step>.xyz (the sweep's step count, as
// in timeseries.csv), each a whole extended-XYZ frame with the step and time
// in its comment line. The last step of a state is final.xyz, not a snapshot.
TEST(Snapshots, EveryIntervalOfEveryStateIsWritten) {
  Scene sc = small_sweep();
  sc.run.checkpoint_interval = 0;
  sc.run.snapshot_interval = 500;
  const fs::path root = test::fresh_temp_dir("drycell_snapshots");
  const SweepResult r = test::run_scene_in(sc, root);
  ASSERT_EQ(r.states.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const fs::path dir = root / (k == 0 ? "state_1.00" : "state_0.60") / "snapshots";
    const long steps = r.states[k].result.steps;
    ASSERT_GE(steps, 500) << "the state must be long enough to take a snapshot";
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    EXPECT_EQ(static_cast<long>(names.size()), (steps - 1) / 500) << dir;
    const long first = (k == 0 ? 0 : r.states[0].result.steps) + 500;
    char name[32];
    std::snprintf(name, sizeof name, "step_%09ld.xyz", first);
    ASSERT_TRUE(fs::exists(dir / name)) << dir / name;
    const std::string frame = read(dir / name);
    std::istringstream in(frame);
    long n = 0;
    std::string comment;
    in >> n;
    in.ignore();
    std::getline(in, comment);
    EXPECT_GT(n, 0);
    EXPECT_NE(comment.find("step " + std::to_string(first) + " t = "), std::string::npos) << comment;
    long lines = 0;
    for (std::string l; std::getline(in, l);) ++lines;
    EXPECT_EQ(lines, n) << "a whole frame: one line per particle";
  }
  fs::remove_all(root);
}

TEST(Checkpoint, ResumeWithoutCheckpointIsAnError) {
  RunOptions o;
  const fs::path root = test::fresh_temp_dir("drycell_ckpt_none");
  o.out_dir = root.string();
  o.resume = true;
  try {
    run_scene(small_sweep(), o);
    FAIL() << "resume without a checkpoint must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint.bin: no checkpoint to resume from"), std::string::npos) << e.what();
  }
  fs::remove_all(root);
}

// A checkpoint is resumed only by the program that wrote it: the same
// revision (a dirty tree's edits named in it) and the same build flags (a
// sanitizer or Debug build is another program). The probe may read it anyway.
TEST(Checkpoint, AnotherProgramsCheckpointIsRefused) {
  const Scene sc = small_sweep();
  const fs::path root = test::fresh_temp_dir("drycell_ckpt_program");
  RunOptions cut;
  cut.out_dir = root.string();
  cut.stop_after_checkpoints = 1;
  EXPECT_THROW(run_scene(sc, cut), SweepInterrupted);
  const std::string path = (root / "checkpoint.bin").string();
  SweepCheckpoint ck = read_checkpoint(path, sc, scene_start_state(sc));
  EXPECT_EQ(ck.revision, program_identity());
  EXPECT_NE(ck.revision.find(build_flags()), std::string::npos);
  ck.revision = git_revision() + " built GNU 12.2.0 Debug: -O0";
  write_checkpoint(path, ck, ck.sweep, ck.sweep_csv, ck.series_csv);
  try {
    read_checkpoint(path, sc, scene_start_state(sc));
    ADD_FAILURE() << "a checkpoint of another build was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("written by program " + ck.revision), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(read_checkpoint(path, sc, scene_start_state(sc), true));
  fs::remove_all(root);
}

// The program's revision is its code's last commit, not the checkout's: a
// commit of docs or tests leaves drycell's bytes, checkpoints and cached
// results current (cmake/git_revision.cmake); uncommitted edits to that code
// are named. Checked against git itself where the source is a git checkout.
TEST(Provenance, TheRevisionIsTheLastCommitOfTheProgramsCode) {
  const std::string src = DRYCELL_SOURCE_DIR;
  auto git = [&](const std::string& args) {
    std::string out;
    if (FILE* p = popen(("git -C '" + src + "' " + args + " 2>/dev/null").c_str(), "r")) {
      char buf[256];
      while (fgets(buf, sizeof buf, p)) out += buf;
      pclose(p);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    return out;
  };
  const std::string code = "app driver io model cmake CMakeLists.txt";
  const std::string last = git("log -1 --format=%H -- " + code);
  if (last.size() < 12) GTEST_SKIP() << "the source is not a git checkout";
  const std::string rev = git_revision();
  EXPECT_EQ(rev.substr(0, 12), last.substr(0, 12)) << rev;
  const bool edited = !git("status --porcelain -- " + code).empty();
  EXPECT_EQ(rev.find("-dirty+") != std::string::npos, edited) << rev;
}

}  // namespace
}  // namespace drycell
