// Case-file errors: each broken copy of the coarse apple case makes
// load_scene throw a CaseError naming the file and the key, in one line; the
// CLI turns it into exit status 2 and one line on stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "case_text.hpp"
#include "helpers.hpp"

namespace drycell {
namespace {
namespace fs = std::filesystem;
using test::read_text;
using test::write_text;
using test::edit;
using test::set_line;

// The case with its [effects] section (the last one) replaced.
std::string with_effects(const std::string& text, const std::string& effects) {
  const size_t at = text.find("[effects]");
  EXPECT_NE(at, std::string::npos);
  return text.substr(0, at) + "[effects]\n" + effects;
}

const char* kListNoEos =
    "list = [\"continuity\", \"pressure_force\", \"viscous_force\", \"wall_stiffness\", \"wall_damping\",\n"
    "        \"wall_fluid_repulsion\", \"wall_fluid_attraction\", \"cell_height\", \"smoothing_length\"]\n";

int line_of(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

bool same_file(const std::string& a, const fs::path& b) {
  return fs::weakly_canonical(fs::path(a)) == fs::weakly_canonical(b);
}

class CaseErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("drycell_case_errors_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "materials");
    fs::create_directories(dir_ / "single_cell");
    material_ = read_text(test::source_path("cases/materials/apple.toml"));
    write_text(dir_ / "materials" / "apple.toml", material_);
    case_ = test::turgor_case_text(test::source_path("cases/turgor/single_cell/apple_fresh_turgor_coarse.toml"));
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_case(const std::string& text) {
    const fs::path p = dir_ / "single_cell" / "case.toml";
    write_text(p, text);
    return p;
  }

  // load_scene must throw; returns the error (or fails the test).
  static CaseError error_of(const fs::path& p) {
    try {
      load_scene(p.string());
    } catch (const CaseError& e) {
      return e;
    }
    ADD_FAILURE() << "load_scene(" << p << ") did not throw";
    return {};
  }

  static void expect_error(const CaseError& e, const fs::path& file, const std::string& key,
                           const std::string& reason_part = "") {
    EXPECT_TRUE(same_file(e.file, file)) << "file '" << e.file << "', expected " << file << " [" << e.what() << "]";
    EXPECT_EQ(e.key, key) << e.what();
    EXPECT_FALSE(e.reason.empty());
    EXPECT_EQ(e.what().find('\n'), std::string::npos) << "not one line: " << e.what();
    if (!reason_part.empty()) {
      EXPECT_NE(e.reason.find(reason_part), std::string::npos) << e.what();
    }
  }

  fs::path dir_;
  std::string material_, case_;
};

// A case file that names no reading and no density update gets the paper's
// protocol (D10) with the half-step density it needs (D24).
TEST_F(CaseErrors, ACaseThatDoesNotSayRunsThePapersProtocol) {
  std::string cell = read_text(test::source_path("cases/single_cell/apple_x06_coarse.toml"));
  cell = set_line(set_line(cell, "reading", ""), "density_update", "");
  const Scene sc = load_scene(write_case(cell).string());
  EXPECT_EQ(sc.drying.reading, DryingReading::PrescribedMoisture);
  EXPECT_TRUE(sc.run.half_step_density);
  // The turgor twin's lists without its reading line: the default reading
  // refuses osmosis in the dried states, by name.
  const fs::path p = write_case(set_line(test::turgor_case_text(test::source_path(
                                             "cases/turgor/single_cell/apple_x06_turgor_coarse.toml")),
                                         "reading", ""));
  expect_error(error_of(p), p, "effects.dried_only", "reading 'prescribed_moisture' needs 'moisture_removal'");
}

TEST_F(CaseErrors, TheUneditedCopyLoads) {
  // The edits below are the only faults: the copy itself is valid.
  const Scene sc = load_scene(write_case(case_).string());
  EXPECT_EQ(sc.name, "apple_fresh_turgor_coarse");
  EXPECT_EQ(sc.material.name, "apple");
}

// A case's name names its run folder (the runner clears it before a run):
// "..", "" or a path would reach outside the runs folder.
TEST_F(CaseErrors, ANameThatIsNotAFolderWordIsRefused) {
  for (const char* bad : {"..", ".", "", "../../..", "a/b", "a,b", "two words"}) {
    const fs::path p = write_case(set_line(case_, "name", std::string("name = \"") + bad + "\""));
    expect_error(error_of(p), p, "case.name", "it names a folder");
  }
  const fs::path ok = write_case(set_line(case_, "name", "name = \"apple-fresh_1.5\""));
  EXPECT_EQ(load_scene(ok.string()).name, "apple-fresh_1.5");
  // The material's name too (it names a study's run folders).
  write_text(dir_ / "materials" / "apple.toml", edit(material_, "name = \"apple\"", "name = \"../apple\""));
  const fs::path p = write_case(case_);
  expect_error(error_of(p), dir_ / "materials" / "apple.toml", "material.name", "it names a folder");
}

TEST_F(CaseErrors, BadTomlSyntax) {
  const std::string text = set_line(case_, "max_steps", "max_steps = = 200000");
  const fs::path p = write_case(text);
  expect_error(error_of(p), p, "line " + std::to_string(line_of(text, "max_steps = =")), "TOML");
}

TEST_F(CaseErrors, UnknownKey) {
  const fs::path p = write_case(edit(case_, "[run]\n", "[run]\nmax_stepz = 3\n"));
  expect_error(error_of(p), p, "run.max_stepz", "unknown key");
}

TEST_F(CaseErrors, UnknownKeyInSubTable) {
  const fs::path p = write_case(edit(case_, "[run.equilibrium]\n", "[run.equilibrium]\nwindwo = 1e-5\n"));
  expect_error(error_of(p), p, "run.equilibrium.windwo", "unknown key");
}

TEST_F(CaseErrors, UnknownTable) {
  const fs::path p = write_case(case_ + "\n[extra]\nx = 1\n");
  expect_error(error_of(p), p, "extra", "unknown key");
}

TEST_F(CaseErrors, UnknownEffect) {
  const fs::path p = write_case(
      with_effects(case_, "list = [\"continuity\", \"warp_drive\", \"wall_stiffness\"]\n"));
  expect_error(error_of(p), p, "effects.list", "warp_drive");
}

TEST_F(CaseErrors, MissingRequiredParameter) {
  const fs::path p = write_case(set_line(case_, "max_steps", ""));
  expect_error(error_of(p), p, "run.max_steps", "missing");
}

TEST_F(CaseErrors, MissingMaterialParameter) {
  write_text(dir_ / "materials" / "apple.toml", set_line(material_, "K", ""));
  const fs::path p = write_case(case_);
  expect_error(error_of(p), dir_ / "materials" / "apple.toml", "parameters.K", "missing");
}

TEST_F(CaseErrors, NegativeMaterialValue) {
  write_text(dir_ / "materials" / "bad.toml",
             set_line(material_, "G", "G = { value = -1, unit = \"Pa\", source = \"test\" }"));
  const fs::path p = write_case(edit(case_, "../materials/apple.toml", "../materials/bad.toml"));
  expect_error(error_of(p), dir_ / "materials" / "bad.toml", "parameters.G", "positive");
}

TEST_F(CaseErrors, ZeroTimeStep) {
  const fs::path p = write_case(set_line(case_, "dt", "dt = 0"));
  expect_error(error_of(p), p, "run.dt", "positive");
}

TEST_F(CaseErrors, NegativeTimeStep) {
  const fs::path p = write_case(set_line(case_, "dt", "dt = -5e-9"));
  expect_error(error_of(p), p, "run.dt", "positive");
}

// [run] kernel (D34): the paper's quartic unless asked, Wendland C2 by name,
// nothing else.
TEST_F(CaseErrors, KernelIsTheQuarticUnlessACaseNamesWendland) {
  EXPECT_EQ(load_scene(write_case(case_).string()).kernel, kernel::Kind::Quartic);
  const Scene w = load_scene(write_case(edit(case_, "[run]\n", "[run]\nkernel = \"wendland_c2\"\n")).string());
  EXPECT_EQ(w.kernel, kernel::Kind::WendlandC2);
  EXPECT_EQ(scene_start_state(w).c.kernel, kernel::Kind::WendlandC2);
  const fs::path p = write_case(edit(case_, "[run]\n", "[run]\nkernel = \"cubic\"\n"));
  expect_error(error_of(p), p, "run.kernel", "one of: quartic, wendland_c2");
}

// [run] settle (docs/time-to-solution.md): a mode name, and [run.fast] only
// where it applies, each factor within its range.
TEST_F(CaseErrors, UnknownSettleMode) {
  const fs::path p = write_case(edit(case_, "[run]\n", "[run]\nsettle = \"quick\"\n"));
  expect_error(error_of(p), p, "run.settle", "one of: dynamics, fast");
}

TEST_F(CaseErrors, FastTableWithoutFastSettle) {
  const fs::path p = write_case(edit(case_, "[run.equilibrium]\n", "[run.fast]\nwall_inertia = 5\n\n[run.equilibrium]\n"));
  expect_error(error_of(p), p, "run.fast", "only with settle");
}

TEST_F(CaseErrors, FastFactorOutOfRange) {
  const std::string fast = edit(case_, "[run]\n", "[run]\nsettle = \"fast\"\n");
  const fs::path p = write_case(edit(fast, "[run.equilibrium]\n", "[run.fast]\nviscosity_factor = 2\n\n[run.equilibrium]\n"));
  expect_error(error_of(p), p, "run.fast.viscosity_factor", "(0, 1]");
  const fs::path q = write_case(edit(fast, "[run.equilibrium]\n", "[run.fast]\nwall_inertia = 0.5\n\n[run.equilibrium]\n"));
  expect_error(error_of(q), q, "run.fast.wall_inertia", "[1, 1000]");
}

TEST_F(CaseErrors, FastUnknownKey) {
  const std::string fast = edit(case_, "[run]\n", "[run]\nsettle = \"fast\"\n");
  const fs::path p = write_case(edit(fast, "[run.equilibrium]\n", "[run.fast]\nwal_inertia = 5\n\n[run.equilibrium]\n"));
  expect_error(error_of(p), p, "run.fast.wal_inertia", "unknown key");
}

// The adaptive ramp's keys (D32) only with ramp = "adaptive"; it needs a
// ramp time to pace and a floor between the density guard's band and 1.
TEST_F(CaseErrors, AdaptiveRampKeysWithoutAdaptiveRamp) {
  const fs::path p = write_case(edit(case_, "ramp_time = 2e-5\n", "ramp_time = 2e-5\nramp_density_floor = 0.9\n"));
  expect_error(error_of(p), p, "drying.ramp_density_floor", "only with ramp = \"adaptive\"");
  const fs::path q = write_case(edit(case_, "ramp_time = 2e-5\n", "ramp_time = 2e-5\nramp = \"smooth\"\n"));
  expect_error(error_of(q), q, "drying.ramp", "adaptive");
}

TEST_F(CaseErrors, AdaptiveRampOutOfRange) {
  const std::string a = edit(case_, "ramp_time = 2e-5\n", "ramp = \"adaptive\"\nramp_time = 2e-5\n");
  const fs::path p = write_case(edit(a, "ramp_time = 2e-5\n", "ramp_time = 0\n"));
  expect_error(error_of(p), p, "drying.ramp_time", "must be positive with ramp");
  const fs::path q = write_case(edit(a, "ramp_time = 2e-5\n", "ramp_time = 2e-5\nramp_density_floor = 1.0\n"));
  expect_error(error_of(q), q, "drying.ramp_density_floor", "below 1");
  const fs::path r = write_case(edit(a, "ramp_time = 2e-5\n", "ramp_time = 2e-5\nramp_density_floor = 0.7\n"));
  expect_error(error_of(r), r, "drying.ramp_density_floor", "above the density guard");
  const fs::path w = write_case(edit(a, "ramp_time = 2e-5\n", "ramp_time = 2e-5\nramp_wait_limit = -1\n"));
  expect_error(error_of(w), w, "drying.ramp_wait_limit", "");
}

TEST_F(CaseErrors, UnknownMaterialFile) {
  const fs::path p = write_case(edit(case_, "../materials/apple.toml", "../materials/quince.toml"));
  expect_error(error_of(p), p, "case.material", "quince.toml");
}

TEST_F(CaseErrors, MissingDependencyInList) {
  // pressure_force (in `list`) without equation_of_state.
  const fs::path p = write_case(with_effects(case_, kListNoEos));
  const CaseError e = error_of(p);
  expect_error(e, p, "effects.list", "equation_of_state");
  EXPECT_NE(e.reason.find("pressure_force"), std::string::npos) << e.what();
}

TEST_F(CaseErrors, MissingDependencyInListWithFreshOnly) {
  // The same fault in `list` while a valid fresh_only list is present: the
  // key must still name `effects.list`, where the offending effect is.
  const fs::path p = write_case(with_effects(case_, std::string(kListNoEos) + "fresh_only = [\"wall_bending\"]\n"));
  const CaseError e = error_of(p);
  expect_error(e, p, "effects.list", "equation_of_state");
  EXPECT_NE(e.reason.find("pressure_force"), std::string::npos) << e.what();
}

TEST_F(CaseErrors, MissingDependencyInFreshOnly) {
  // The fault is in fresh_only: osmosis needs equation_of_state, which is not
  // listed, and nothing in `list` needs it.
  const fs::path p = write_case(with_effects(
      case_,
      "list = [\"continuity\", \"viscous_force\", \"wall_stiffness\", \"wall_fluid_repulsion\"]\n"
      "fresh_only = [\"osmotic_mass_transfer\"]\n"));
  const CaseError e = error_of(p);
  expect_error(e, p, "effects.fresh_only", "osmotic_mass_transfer");
}

TEST_F(CaseErrors, DuplicateEffect) {
  const fs::path p = write_case(with_effects(case_, "list = [\"wall_stiffness\", \"wall_bending\", \"wall_stiffness\"]\n"));
  expect_error(error_of(p), p, "effects.list", "twice");
}

TEST_F(CaseErrors, StatesNotStartingAtOne) {
  const fs::path p = write_case(set_line(case_, "states", "states = [0.8, 0.6]"));
  expect_error(error_of(p), p, "drying.states", "1.0");
}

TEST_F(CaseErrors, StatesNotDecreasing) {
  const fs::path p = write_case(set_line(case_, "states", "states = [1.0, 0.6, 0.8]"));
  expect_error(error_of(p), p, "drying.states", "decrease");
}

TEST_F(CaseErrors, StatesSharingAResultFolder) {
  const fs::path p = write_case(set_line(case_, "states", "states = [1.0, 0.999]"));
  expect_error(error_of(p), p, "drying.states", "state_1.00");
}

TEST_F(CaseErrors, CliReportsOneLineAndExitsWithTwo) {
  const fs::path p = write_case(set_line(case_, "dt", "dt = 0"));
  for (const char* cmd : {"check", "run"}) {
    const fs::path err = dir_ / (std::string(cmd) + ".stderr");
    std::string line = std::string("'") + DRYCELL_BINARY + "' " + cmd + " '" + p.string() + "'";
    if (std::string(cmd) == "run") line += " --quiet --out '" + (dir_ / "out").string() + "'";
    line += " > /dev/null 2> '" + err.string() + "'";
    const int status = std::system(line.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << line;
    EXPECT_EQ(WEXITSTATUS(status), 2) << line;
    const std::string text = read_text(err);
    ASSERT_FALSE(text.empty()) << cmd << ": nothing on stderr";
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << cmd << ": not one line:\n" << text;
    EXPECT_NE(text.find(p.filename().string()), std::string::npos) << cmd << ": " << text;
    EXPECT_NE(text.find("run.dt"), std::string::npos) << cmd << ": " << text;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << cmd << ": a bad case must not start a run folder";
  }
}

}  // namespace
}  // namespace drycell
