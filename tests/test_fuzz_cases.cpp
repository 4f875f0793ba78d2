// Fuzzing the loader through the real command (issue 16): malformed copies of
// the library's quick cases (syntax, types, integer ranges, nan and inf,
// missing and unknown keys, bad paths, unphysical values), made from a fixed
// seed. Every one must make `drycell check` (and, for some, `drycell run`)
// exit 2 with exactly one line on stderr naming the case file; every
// unedited case must pass `check`. A crash, a hang, an exception naming no
// file or a second line fails the test with the case text.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "case_text.hpp"
#include "helpers.hpp"

namespace drycell {
namespace {
namespace fs = std::filesystem;

struct Mutant {
  std::string what;  // the edit, for the failure message
  std::string text;
};

// key = value lines of a case, by key (the first line of a multi-line array).
std::map<std::string, std::string> key_lines(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos || line[0] == '#' || line[0] == ' ' || line[0] == '"') continue;
    std::string k = line.substr(0, eq);
    k.erase(k.find_last_not_of(" \t") + 1);
    out[k] = line;
  }
  return out;
}

// Replace the line of `key` by `key = value` (for `list`, the whole array to
// its closing bracket); an empty value deletes the key.
std::string set_value(const std::string& text, const std::string& key, const std::string& value) {
  const auto lines = key_lines(text);
  const auto it = lines.find(key);
  if (it == lines.end()) return text;
  std::string out = text;
  const size_t at = out.find(it->second + "\n");
  const std::string repl = value.empty() ? "" : key + " = " + value;
  size_t len = it->second.size();
  if (key == "list") {  // the whole array, to its closing bracket
    len = out.find(']', at) + 1 - at;
  }
  out.replace(at, len, repl);
  return out;
}

std::string remove_key(const std::string& text, const std::string& key) { return set_value(text, key, ""); }

class Fuzz : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("drycell_fuzz_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "materials");
    fs::create_directories(dir_ / "cases");
    for (const char* m : {"apple", "grape"})
      test::write_text(dir_ / "materials" / (std::string(m) + ".toml"),
                       test::read_text(test::source_path(std::string("cases/materials/") + m + ".toml")));
    for (const auto& sub : {"single_cell", "tissue"})
      for (const auto& e : fs::directory_iterator(test::source_path(std::string("cases/") + sub)))
        if (e.path().filename().string().find("_quick.toml") != std::string::npos)
          bases_.push_back(test::read_text(e.path()));
    std::sort(bases_.begin(), bases_.end());  // directory order is not fixed
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs the command on `text`; returns "" if it behaved, else what went wrong.
  std::string judge(const std::string& text, const std::string& cmd, int want_status, int n) {
    const fs::path c = dir_ / "cases" / ("case_" + std::to_string(n) + ".toml"), err = dir_ / "stderr.txt";
    test::write_text(c, text);
    std::string line = std::string("'") + DRYCELL_BINARY + "' " + cmd + " '" + c.string() + "'";
    if (cmd == "run") line += " --quiet --threads 1 --out '" + (dir_ / "out").string() + "'";
    line += " > /dev/null 2> '" + err.string() + "'";
    const int st = std::system(line.c_str());
    const std::string e = test::read_text(err);
    std::string bad;
    if (!WIFEXITED(st)) bad = "killed by a signal";
    else if (WEXITSTATUS(st) != want_status) bad = "exit " + std::to_string(WEXITSTATUS(st));
    else if (want_status == 2 && std::count(e.begin(), e.end(), '\n') != 1) bad = "not one line on stderr";
    else if (want_status == 2 && e.find("drycell: " + c.string() + ": ") != 0) bad = "the line does not name the file";
    else if (fs::exists(dir_ / "out")) bad = "a refused case started a run folder";
    fs::remove_all(dir_ / "out");
    return bad.empty() ? "" : bad + "\nstderr: " + e;
  }

  fs::path dir_;
  std::vector<std::string> bases_;
};

// The integer keys and values outside their ranges (docs/case-files.md).
const std::vector<std::pair<std::string, std::vector<std::string>>> kIntegers = {
    {"wall_particles_per_side", {"2147483648", "4294967304", "-6", "1", "100001", "9223372036854775807"}},
    {"rows", {"2147483648", "4294967304", "0", "-7", "1000001", "2e9"}},
    {"max_steps", {"0", "-1", "1000000000001", "9223372036854775807", "4.5"}},
    {"check_interval", {"0", "-100", "4294967304000", "1.0"}},
    {"sample_interval", {"0", "-1", "9223372036854775807"}},
    {"windows", {"0", "2147483648", "4294967304", "1001", "2.0"}},
    {"cells_per_row", {"[4294967300, 3]", "[0, 5]", "[6, -5]", "[]", "[2147483648]", "[6.0, 5]"}},
    {"removed_cells", {"[4294967304]", "[-1]", "[2147483647]", "[8, 8]", "[0]", "[1.5]"}},
};

// Float keys: nan, inf and values outside their ranges.
const std::vector<std::string> kFloats = {"dt", "max_time", "fluid_wall_gap", "window", "pressure_tol", "mass_tol",
                                          "area_tol", "speed_tol", "ramp_time", "turgor_exponent", "relaxation_time",
                                          "dt_factor"};
const std::vector<std::string> kBadFloats = {"nan", "inf", "-inf", "-1.0", "+nan", "-0.5e300"};

// Values of the wrong type for each key (never an integer for a float key,
// which TOML and the loader accept as the number it is).
const std::vector<std::string> kWrongTypes = {"\"abc\"", "true", "[1, 2]", "{ value = 1 }", "1979-05-27"};

std::vector<Mutant> mutants(const std::vector<std::string>& bases, std::uint64_t seed) {
  test::Rng rng(seed);
  auto pick = [&](size_t n) { return static_cast<size_t>((rng.uniform() + 1.0) / 2.0 * n) % n; };
  std::vector<Mutant> out;
  auto add = [&](const std::string& what, const std::string& text) { out.push_back({what, text}); };
  for (size_t b = 0; b < bases.size(); ++b) {
    const std::string& t = bases[b];
    const auto lines = key_lines(t);
    const bool tissue = t.find("scene = \"tissue\"") != std::string::npos;
    // Syntax.
    add("syntax: key = = value", set_value(t, "max_steps", "= 5"));
    add("syntax: unclosed table header", t + "\n[run.equilibrium\n");
    add("syntax: unterminated string", set_value(t, "name", "\"unterminated"));
    add("syntax: duplicate key", t + "\n[case]\nname = \"again\"\n");
    add("syntax: stray text", "this is not toml\n" + t);
    add("syntax: truncated inside the effect list", t.substr(0, t.find("list = [") + 12));
    // Integer ranges: one value per key from its list, chosen by the seed.
    for (const auto& [key, values] : kIntegers)
      if (lines.count(key)) {
        const std::string v = values[pick(values.size())];
        add("range: " + key + " = " + v, set_value(t, key, v));
      }
    // nan, inf, out of range floats.
    for (int k = 0; k < 3; ++k) {
      const std::string& key = kFloats[pick(kFloats.size())];
      const std::string& v = kBadFloats[pick(kBadFloats.size())];
      if (lines.count(key)) add("float: " + key + " = " + v, set_value(t, key, v));
    }
    add("float: states with nan", set_value(t, "states", "[1.0, nan]"));
    add("float: rho_band with inf", t.substr(0, t.find("[effects]")) + "[run.stability]\nrho_band = [0.8, inf]\n\n" +
                                         t.substr(t.find("[effects]")));
    add("float: height_band with inf", t.substr(0, t.find("[effects]")) +
                                           "[run.stability]\nheight_band = [0.5, inf]\n\n" +
                                           t.substr(t.find("[effects]")));
    // Wrong types: two keys, one wrong value each.
    std::vector<std::string> keys;
    for (const auto& [k, v] : lines) keys.push_back(k);
    for (int k = 0; k < 2; ++k) {
      const std::string& key = keys[pick(keys.size())];
      std::string v = kWrongTypes[pick(kWrongTypes.size())];
      if ((key == "name" || key == "description" || key == "material") && v == "\"abc\"") v = "5";
      if (key == "dt" && v == "\"abc\"") v = "\"automatic\"";
      if (key == "reading" || key == "scene" || key == "on_failure") v = v == "\"abc\"" ? "\"sideways\"" : v;
      add("type: " + key + " = " + v, set_value(t, key, v));
    }
    // Missing required keys.
    std::vector<std::string> required = {"name", "material", "scene", "wall_particles_per_side", "states", "dt",
                                         "max_steps", "max_time", "list"};
    if (tissue) required.insert(required.end(), {"rows", "cells_per_row"});
    const std::string& gone = required[pick(required.size())];
    add("missing: " + gone, remove_key(t, gone));
    // Unknown keys and tables.
    const char* sections[] = {"[case]\n", "[geometry]\n", "[drying]\n", "[run]\n", "[run.equilibrium]\n", "[effects]\n"};
    const std::string sec = sections[pick(6)];
    add("unknown key in " + sec, test::edit(t, sec, sec + "bogus_key = 1\n"));
    add("unknown table", t + "\n[bogus]\nx = 1\n");
    // Bad paths.
    const char* paths[] = {"\".\"", "\"\"", "\"/dev/zero\"", "\"../materials\"", "\"../materials/quince.toml\"",
                           "\"../materials/apple.toml/x\"", "\"/\""};
    const std::string p = paths[pick(7)];
    add("path: material = " + p, set_value(t, "material", p));
    // Unphysical combinations.
    add("unphysical: fluid_wall_gap = 8", set_value(t, "fluid_wall_gap", "8.0"));
    add("unphysical: empty effect list", set_value(t, "list", "[]"));
    add("unphysical: states not from 1.0", set_value(t, "states", "[0.5]"));
    add("unphysical: rho_band reversed", t.substr(0, t.find("[effects]")) + "[run.stability]\nrho_band = [1.2, 0.8]\n\n" +
                                             t.substr(t.find("[effects]")));
  }
  return out;
}

TEST_F(Fuzz, UneditedQuickCasesPassCheck) {
  ASSERT_GE(bases_.size(), 20u);
  for (size_t k = 0; k < bases_.size(); ++k) EXPECT_EQ(judge(bases_[k], "check", 0, static_cast<int>(k)), "");
}

// Four shards of the same mutant list, so ctest -j runs them side by side.
class FuzzShard : public Fuzz, public ::testing::WithParamInterface<int> {};

TEST_P(FuzzShard, EveryMutantExitsTwoWithOneLineNamingTheFile) {
  const auto ms = mutants(bases_, 16);
  ASSERT_GE(ms.size(), 300u);
  RecordProperty("mutants", static_cast<int>(ms.size()));
  int n = 0, failures = 0;
  for (const Mutant& m : ms) {
    if (n % 4 != GetParam()) {
      ++n;
      continue;
    }
    // Most through `check`; every seventh through `run` too (the same loader,
    // and the run folder must not be started).
    for (const char* cmd : {"check", "run"}) {
      if (std::string(cmd) == "run" && n % 7 != 0) continue;
      const std::string bad = judge(m.text, cmd, 2, n);
      if (!bad.empty() && ++failures <= 10) ADD_FAILURE() << cmd << " [" << m.what << "]: " << bad << "\n" << m.text;
    }
    ++n;
  }
  EXPECT_EQ(failures, 0) << failures << " of the shard's mutants misbehaved";
}

INSTANTIATE_TEST_SUITE_P(Mutants, FuzzShard, ::testing::Values(0, 1, 2, 3));

// The case path itself: a directory, a device, an empty name.
TEST_F(Fuzz, CasePathsThatAreNotFiles) {
  for (const std::string& p : {dir_.string(), std::string("/dev/zero"), std::string("/dev/null")}) {
    const fs::path err = dir_ / "stderr.txt";
    const int st = std::system((std::string("'") + DRYCELL_BINARY + "' check '" + p + "' 2> '" + err.string() + "'").c_str());
    ASSERT_TRUE(WIFEXITED(st)) << p;
    EXPECT_EQ(WEXITSTATUS(st), 2) << p;
    const std::string e = test::read_text(err);
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
    EXPECT_EQ(e.find("drycell: " + p + ": "), 0u) << e;
  }
}

}  // namespace
}  // namespace drycell
