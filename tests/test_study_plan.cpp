// A study's expansion into case files (validation/study/): seeded pore
// layouts valid by the loader's rules, deterministic names and plans, the
// material copies of a parameter axis, and input errors that name the key.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "helpers.hpp"
#include "io/atomic_file.hpp"
#include "io/run_folder.hpp"
#include "validation/study/layouts.hpp"
#include "validation/study/plan.hpp"
#include "validation/study/slurm.hpp"
#include "validation/study/spec.hpp"
#include "validation/study/text_edit.hpp"

namespace drycell::study {
namespace {
namespace fs = std::filesystem;

Layout honeycomb39() {
  Layout lay;
  lay.per_side = 6;
  lay.row_counts = {6, 5, 6, 5, 6, 5, 6};
  return lay;
}

TEST(StudyLayouts, RandomNumbersAreOurOwnAndRepeatable) {
  SplitMix64 a(42), b(42), c(43);
  for (int k = 0; k < 5; ++k) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
  SplitMix64 g(7);
  std::set<uint64_t> seen;
  for (int k = 0; k < 2000; ++k) {
    const uint64_t v = g.below(5);
    ASSERT_LT(v, 5u);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 5u);
  // The published SplitMix64 (Steele, Lea & Flood 2014; Vigna's reference
  // code): seed 0 gives 0xe220a8397b1dcdaf first, seed 42 the three below -
  // the same numbers on every machine and compiler, not only within a run.
  EXPECT_EQ(SplitMix64(0).next(), 0xe220a8397b1dcdafull);
  SplitMix64 r(42);
  EXPECT_EQ(r.next(), 0xbdd732262feb6e95ull);
  EXPECT_EQ(r.next(), 0x28efe333b266f103ull);
  EXPECT_EQ(r.next(), 0x47526757130f9f52ull);
  EXPECT_EQ(layout_seed(1, "porous05", 3), layout_seed(1, "porous05", 3));
  EXPECT_NE(layout_seed(1, "porous05", 3), layout_seed(1, "porous05", 4));
  EXPECT_NE(layout_seed(1, "porous05", 3), layout_seed(1, "porous10", 3));
}

TEST(StudyLayouts, EveryLayoutPassesTheLoaderRules) {
  const Material m = load_material(test::source_path("cases/materials/apple.toml"));
  const Layout base = honeycomb39();
  const Honeycomb h = honeycomb_of(base, 0.5 * m.D0, m.Tp);
  // How many layouts each pore count has (2, 4, 6, 7 removed: the library's 5-20 %).
  EXPECT_EQ(all_layouts(h, 2).size(), 100u);
  EXPECT_EQ(all_layouts(h, 4).size(), 267u);
  EXPECT_EQ(all_layouts(h, 6).size(), 14u);
  // Seven pores fit one way only: the library's porous20 (tools/make_cases.py).
  ASSERT_EQ(all_layouts(h, 7).size(), 1u);
  EXPECT_EQ(all_layouts(h, 7)[0], (std::vector<int>{8, 12, 15, 19, 23, 26, 30}));
  EXPECT_TRUE(all_layouts(h, 8).empty());
  for (int count : {2, 4, 6}) {
    std::vector<std::vector<int>> taken;
    for (int k = 0; k < 8; ++k) {
      const auto cells = draw_layout(h, count, layout_seed(2015, "l" + std::to_string(count), k), taken);
      ASSERT_EQ(static_cast<int>(cells.size()), count);
      Layout lay = base;
      lay.removed = cells;
      EXPECT_EQ(check_pores(lay, 0.5 * m.D0, m.Tp), "") << "count " << count << " layout " << k;
      EXPECT_EQ(std::count(taken.begin(), taken.end(), cells), 0) << "layouts must differ";
      taken.push_back(cells);
    }
  }
  // The same seed draws the same layout again.
  EXPECT_EQ(draw_layout(h, 4, 99, {}), draw_layout(h, 4, 99, {}));
}

TEST(StudyLayouts, TooManyLayoutsIsAnError) {
  // The mini tissue (5 rows of 4/3) has one way only to hold two pores.
  Layout lay;
  lay.per_side = 6;
  lay.row_counts = {4, 3, 4, 3, 4};
  const Material m = load_material(test::source_path("cases/materials/apple.toml"));
  const Honeycomb h = honeycomb_of(lay, 0.5 * m.D0, m.Tp);
  const auto first = draw_layout(h, 2, 1, {});
  EXPECT_THROW(draw_layout(h, 2, 2, {first}), std::runtime_error);
}

TEST(StudyTextEdit, KeysAndMaterialValues) {
  const std::string c = "[case]\nname = \"x\"\n[geometry]\nname_like = 1\nremoved_cells = [8]\n";
  const std::string e = set_key(c, "geometry", "removed_cells", "[5, 12]");
  EXPECT_NE(e.find("removed_cells = [5, 12]\n"), std::string::npos);
  EXPECT_NE(e.find("name = \"x\""), std::string::npos);
  EXPECT_THROW(set_key(c, "geometry", "name", "\"y\""), std::runtime_error);  // name is in [case]
  EXPECT_THROW(set_key(c, "drying", "states", "[1.0]"), std::runtime_error);
  const std::string mat = read_file(test::source_path("cases/materials/apple.toml"));
  EXPECT_DOUBLE_EQ(material_value(mat, "k_wc"), 4e4);
  EXPECT_DOUBLE_EQ(material_value(mat, "lj_calibration"), 100.0);
  EXPECT_DOUBLE_EQ(material_value(set_material_value(mat, "k_wc", 3e4), "k_wc"), 3e4);
  EXPECT_DOUBLE_EQ(material_value(set_material_value(mat, "lj_calibration", 80.5), "lj_calibration"), 80.5);
  EXPECT_DOUBLE_EQ(material_value(set_material_value(mat, "a", 0.15), "a"), 0.15);
  EXPECT_DOUBLE_EQ(material_value(set_material_value(mat, "a", 0.15), "attraction_range"), 1.5);
  EXPECT_THROW(material_value(mat, "nonsense"), std::runtime_error);
  EXPECT_EQ(toml_number(3), "3.0");
  EXPECT_EQ(file_tag(0.15), "0p15");
  EXPECT_EQ(file_tag(30000), "30000");
}

TEST(StudyPlan, SmokeStudyExpandsDeterministically) {
  const StudySpec spec = load_study_file(test::source_path("studies/smoke.toml"));
  const fs::path dir = drycell::test::temp_path("drycell_study_plan_test");
  fs::remove_all(dir);
  const Plan a = make_plan(spec, DRYCELL_SOURCE_DIR, (dir / "a").string());
  write_plan_files(a);
  const Plan b = make_plan(spec, DRYCELL_SOURCE_DIR, (dir / "b").string());
  write_plan_files(b);
  // dense 1 + pore1 2 + k_wc on pore1 layout 0 = 4 runs.
  ASSERT_EQ(a.runs.size(), 4u);
  EXPECT_EQ(a.runs[0].name, "apple_dense_L00_k6");
  EXPECT_EQ(a.runs[1].name, "apple_pore1_L00_k6");
  EXPECT_EQ(a.runs[3].name, "apple_pore1_L00_k_wc-30000_k6");
  EXPECT_FALSE(a.runs[3].ensemble);
  EXPECT_EQ(a.runs[3].cells, a.runs[1].cells);  // the parameter runs on the same layout
  EXPECT_NE(a.runs[1].cells, a.runs[2].cells);
  EXPECT_NE(a.runs[1].seed, 0u);
  for (const auto& r : a.runs) {
    const Scene sc = load_scene(r.case_file);  // every generated case passes the loader
    EXPECT_EQ(sc.name, r.name);
    EXPECT_EQ(sc.layout.removed, r.cells);
    EXPECT_EQ(sc.states, (std::vector<double>{1.0, 0.9}));
    EXPECT_GT(r.particles, 1000);
  }
  EXPECT_DOUBLE_EQ(load_scene(a.runs[3].case_file).material.k_wc, 3e4);
  // The plan does not depend on where the study folder is.
  EXPECT_EQ(read_file((dir / "a/plan.csv").string()), read_file((dir / "b/plan.csv").string()));
  EXPECT_EQ(read_file(a.runs[1].case_file), read_file(b.runs[1].case_file));
  EXPECT_TRUE(fs::exists(dir / "a/plan.json"));
  fs::remove_all(dir);
}

TEST(StudyPlan, PorosityStudyLayoutsPerLevel) {
  const StudySpec spec = load_study_file(test::source_path("studies/porosity.toml"));
  const fs::path dir = drycell::test::temp_path("drycell_study_porosity_plan_test");
  fs::remove_all(dir);
  const Plan p = make_plan(spec, DRYCELL_SOURCE_DIR, dir.string());
  std::map<std::pair<std::string, std::string>, int> per;
  for (const auto& r : p.runs)
    if (r.ensemble) ++per[{r.material, r.level}];
  for (const std::string mat : {"apple", "grape"}) {
    EXPECT_EQ((per[{mat, "dense"}]), 1);
    for (const std::string l : {"porous05", "porous10", "porous15"}) EXPECT_EQ((per[{mat, l}]), 8) << mat << l;
    EXPECT_EQ((per[{mat, "porous20"}]), 1);  // the only layout of 7 pores
  }
  fs::remove_all(dir);
}

// The calibration study of the prescribed cells: a material axis copies the
// material file; fluid_wall_gap, a case key, is set in the case file and
// keeps the base material. Single-cell bases, no porosity levels.
TEST(StudyPlan, CaseKeyAxisEditsTheCaseFile) {
  const StudySpec spec = load_study_file(test::source_path("studies/calibration_cells.toml"));
  const fs::path dir = drycell::test::temp_path("drycell_study_calibration_plan_test");
  fs::remove_all(dir);
  const Plan p = make_plan(spec, DRYCELL_SOURCE_DIR, dir.string());
  int gap_runs = 0;
  for (const auto& r : p.runs) {
    const Scene sc = load_scene(r.case_file);
    EXPECT_EQ(sc.scene_kind, "single_cell") << r.name;
    EXPECT_EQ(sc.states.back(), 0.3) << r.name;
    if (r.parameter == "fluid_wall_gap") {
      ++gap_runs;
      EXPECT_DOUBLE_EQ(r.base_value, 1.0);
      EXPECT_DOUBLE_EQ(sc.layout.fluid_gap, r.value) << r.name;
      EXPECT_EQ(fs::path(r.material_file).filename().string(), r.material + ".toml");  // the base material
    } else if (r.parameter == "k_wc") {
      EXPECT_NE(fs::path(r.material_file).filename().string(), r.material + ".toml");
      EXPECT_DOUBLE_EQ(sc.material.k_wc, r.value);
      EXPECT_DOUBLE_EQ(sc.layout.fluid_gap, 1.0);
    }
  }
  EXPECT_EQ(gap_runs, 4);  // two values, two materials
  fs::remove_all(dir);
}

std::string study_error(const std::string& body) {
  const fs::path p = drycell::test::temp_path("drycell_bad_study.toml");
  std::ofstream(p) << "[study]\nname = \"t\"\nbase = [\"cases/turgor/tissue/apple_mini_turgor_quick.toml\"]\nseed = 1\n" << body;
  try {
    const StudySpec s = load_study_file(p.string());
    make_plan(s, DRYCELL_SOURCE_DIR, (drycell::test::temp_path("drycell_bad_study")).string());
  } catch (const CaseError& e) {
    return e.key + ": " + e.reason;
  }
  return "";
}

TEST(StudyPlan, BadStudiesNameTheKey) {
  EXPECT_EQ(study_error("[porosity]\nlayouts = 2\nlevels = [{ name = \"p_1\", removed = 1 }]\n").rfind("porosity.levels[0].name", 0), 0u);
  // Not blamed on the generated case file: the study's key.
  EXPECT_EQ(study_error("[porosity]\nlayouts = 2\nlevels = [{ name = \"20%\", removed = 1 }]\n").rfind("porosity.levels[0].name", 0), 0u);
  EXPECT_EQ(study_error("[porositty]\n").rfind("porositty: unknown key", 0), 0u);
  EXPECT_NE(study_error("[porosity]\nlayouts = 3\nlevels = [{ name = \"two\", removed = 2 }]\n").find("ask for fewer"),
            std::string::npos);
  EXPECT_NE(study_error("[[parameter]]\nname = \"nonsense\"\nvalues = [1.0]\n").find("nonsense"), std::string::npos);
  EXPECT_EQ(study_error("[[parameter]]\nname = \"a\"\n").rfind("parameter[0].values", 0), 0u);
  EXPECT_EQ(study_error("[sensitivity]\nlevels = [\"x\"]\n").rfind("sensitivity.levels", 0), 0u);
  // The study's own key, not a generated case file's.
  EXPECT_EQ(study_error("states = [0.9, 1.0]\n").rfind("study.states: must start with 1.0", 0), 0u);
  EXPECT_EQ(study_error("states = [1.0, 0.9, 0.95]\n").rfind("study.states: must decrease", 0), 0u);
  // A value listed twice would give one run folder to two runs.
  EXPECT_EQ(study_error("[resolution]\nvalues = [4, 4]\n").rfind("resolution.values: gives the run", 0), 0u)
      << study_error("[resolution]\nvalues = [4, 4]\n");
}

// The study's name names its folder under runs/ and reports/out/: ".." or a
// path would put (and clear) results outside them.
TEST(StudyPlan, ANameThatIsNotAFolderWordIsRefused) {
  for (const char* bad : {"..", "a/b", ""}) {
    const fs::path p = drycell::test::temp_path("drycell_bad_study_name.toml");
    std::ofstream(p) << "[study]\nname = \"" << bad
                     << "\"\nbase = [\"cases/turgor/tissue/apple_mini_turgor_quick.toml\"]\nseed = 1\n";
    try {
      load_study_file(p.string());
      ADD_FAILURE() << "name '" << bad << "' accepted";
    } catch (const CaseError& e) {
      EXPECT_EQ(e.key, "study.name") << e.what();
      EXPECT_NE(e.reason.find("it names a folder"), std::string::npos) << e.what();
    }
  }
}

TEST(StudyEngine, SlurmResourcesFromCaseSize) {
  SlurmSpec s;
  s.min_time_min = 10, s.time_factor = 3;
  PlannedRun small, big;
  small.particles = 4000, small.estimate_s = 60;
  big.particles = 60000, big.estimate_s = 36000;
  const Resources a = resources_for(small, s), b = resources_for(big, s);
  EXPECT_EQ(a.cpus, 1);
  EXPECT_EQ(a.time_min, 10);  // the floor
  EXPECT_EQ(a.mem_mb % 64, 0);
  EXPECT_EQ(b.cpus, 2);
  EXPECT_EQ(b.time_min, 900);  // 36000 s x 3 / 60 / 2 cpus
  EXPECT_GT(b.mem_mb, a.mem_mb);
}

// The array task's script (task.sh) without Slurm: a task killed at its time
// limit (checkpoint and key left) is continued with --resume in its folder; a
// folder of another key, or whose continued run failed, starts over; a stale
// exit code never outlives the task that wrote it. Starting over deletes
// nothing but the task's keys (drycell clears its own results under the
// folder's lock), and a folder another drycell holds is not touched.
TEST(StudyEngine, TaskScriptContinuesAKilledTaskAndStartsOverOtherwise) {
  const fs::path dir = test::fresh_temp_dir("drycell_task_script");
  fs::create_directories(dir);
  const fs::path script = dir / "task.sh", fake = dir / "fake.sh", calls = dir / "calls.txt", list = dir / "tasks.txt";
  const fs::path folder = dir / "run";
  std::ofstream(script) << task_script();
  std::ofstream(fake) << "#!/bin/bash\necho \"$*\" >> '" << calls.string() << "'\nexit ${FAKE_RC:-0}\n";
  fs::permissions(script, fs::perms::owner_all);
  fs::permissions(fake, fs::perms::owner_all);
  const std::string key = "0123abcd lowest_state 0.300000";
  std::ofstream(list) << folder.string() << "\t" << key << "\t'" << fake.string() << "' run case.toml\n";
  auto task = [&](int rc) {
    const std::string cmd = "SLURM_ARRAY_TASK_ID=0 FAKE_RC=" + std::to_string(rc) + " bash '" + script.string() +
                            "' '" + list.string() + "' > /dev/null 2>&1";
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  auto last_call = [&] {
    std::ifstream in(calls);
    std::string line, last;
    while (std::getline(in, line)) last = line;
    return last;
  };
  auto text = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  auto killed = [&](const std::string& started_with) {  // what a task killed mid-run leaves
    fs::remove(folder / "input.key");
    std::ofstream(folder / "checkpoint.bin") << "x";
    std::ofstream(folder / "input.key.partial") << started_with;
    std::ofstream(folder / "exit_code") << "3\n";  // an earlier attempt's
    std::ofstream(folder / "kept.txt") << "from the first attempt";
  };

  EXPECT_EQ(task(0), 0);  // a first run: a fresh folder, no --resume, the key written last
  EXPECT_EQ(last_call().find("--resume"), std::string::npos) << last_call();
  EXPECT_EQ(text(folder / "input.key"), key);
  EXPECT_FALSE(fs::exists(folder / "input.key.partial"));

  killed(key);
  EXPECT_EQ(task(0), 0);  // continued in its folder
  EXPECT_NE(last_call().find("--resume"), std::string::npos) << last_call();
  EXPECT_TRUE(fs::exists(folder / "kept.txt"));
  EXPECT_EQ(text(folder / "exit_code"), "0\n");
  EXPECT_EQ(text(folder / "input.key"), key);

  killed(key);
  EXPECT_EQ(task(3), 3);  // the continued run fails: it forgets its key ...
  EXPECT_FALSE(fs::exists(folder / "input.key.partial"));
  EXPECT_EQ(text(folder / "exit_code"), "3\n");
  EXPECT_EQ(task(0), 0);  // ... and the next attempt starts over
  EXPECT_EQ(last_call().find("--resume"), std::string::npos) << last_call();
  EXPECT_TRUE(fs::exists(folder / "kept.txt"));  // not drycell's: the script deletes nothing of it

  killed("another key");
  EXPECT_EQ(task(7), 7);  // started with other inputs: starts over, the old key and exit code gone first
  EXPECT_EQ(last_call().find("--resume"), std::string::npos) << last_call();
  EXPECT_EQ(text(folder / "exit_code"), "7\n");
  EXPECT_FALSE(fs::exists(folder / "input.key"));
  EXPECT_TRUE(fs::exists(folder / "input.key.partial"));  // a checkpoint is there: kept to be continued

  {  // another drycell writes to the folder: the task leaves everything as it was
    const RunFolderLock held(folder.string());
    const std::string calls_before = text(calls);
    EXPECT_EQ(task(0), 2);
    EXPECT_EQ(text(calls), calls_before);
    EXPECT_EQ(text(folder / "exit_code"), "7\n");
    EXPECT_EQ(text(folder / "input.key.partial"), key);
  }
  fs::remove(folder / "checkpoint.bin");
  EXPECT_EQ(task(4), 4);  // a fresh run failed with nothing to continue: it forgets its key
  EXPECT_FALSE(fs::exists(folder / "input.key.partial"));
  EXPECT_FALSE(fs::exists(folder / "input.key"));
  fs::remove_all(dir);
}

TEST(StudyEngine, ReadsSlurmKeyValueLines) {
  const auto kv = parse_key_values(
      "JobId=2 UserId=root(0) Name=wrap JobState=COMPLETED Partition=debug ArrayJobId=1 ArrayTaskId=0 ExitCode=0:0");
  EXPECT_EQ(kv.at("JobState"), "COMPLETED");
  EXPECT_EQ(kv.at("ArrayJobId"), "1");
  EXPECT_EQ(kv.at("ArrayTaskId"), "0");
}

}  // namespace
}  // namespace drycell::study
