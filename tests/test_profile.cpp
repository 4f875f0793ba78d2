// Validation profiles: every key is checked before anything runs. A typo in a
// required check group, an unknown key, a case listed twice (two runs would
// share one run folder) or a missing study file is a one-line error naming
// the file and the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "helpers.hpp"
#include "io/scene.hpp"
#include "validation/checks.hpp"
#include "validation/profile.hpp"
#include "validation/reference.hpp"

namespace drycell {
namespace {
namespace fs = std::filesystem;
using validation::load_profile;

const char* kSmoke = R"([profile]
name = "t"
description = "test profile"

[cases]
list = ["cases/turgor/single_cell/apple_x06_turgor_coarse.toml", "cases/turgor/tissue/apple_mini_turgor_quick.toml"]
lowest_state = 0.3

[checks]
required = ["equilibrium", "moisture"]
judged_reading = "prescribed_moisture"

[accuracy]
study = "bench/accuracy/smoke.toml"
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The CaseError a profile text gives ("" when it loads).
std::string error_of(const std::string& text) {
  const fs::path dir = test::fresh_temp_dir("drycell_profile_test");
  fs::create_directories(dir);
  const std::string file = (dir / "p.toml").string();
  std::ofstream(file) << text;
  try {
    load_profile(file, DRYCELL_SOURCE_DIR, "p");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

TEST(Profile, TheShippedFormLoads) {
  const fs::path dir = test::fresh_temp_dir("drycell_profile_ok");
  fs::create_directories(dir);
  std::ofstream(dir / "p.toml") << kSmoke;
  const auto p = load_profile((dir / "p.toml").string(), DRYCELL_SOURCE_DIR, "p");
  EXPECT_EQ(p.name, "t");
  EXPECT_EQ(p.cases.size(), 2u);
  EXPECT_DOUBLE_EQ(p.lowest_state, 0.3);
  EXPECT_EQ(p.required, (std::set<std::string>{"equilibrium", "moisture"}));
  EXPECT_EQ(p.judged_reading, "prescribed_moisture");
  ASSERT_TRUE(p.accuracy_study.has_value());
  for (const char* name : {"smoke", "quick", "stability", "paper", "turgor"})
    EXPECT_NO_THROW(load_profile(test::source_path(std::string("validation/profiles/") + name + ".toml"),
                                 DRYCELL_SOURCE_DIR, name))
        << name;
}

TEST(Profile, AMistypedRequiredGroupIsAnError) {
  const std::string e = error_of(replaced(kSmoke, "\"equilibrium\", \"moisture\"", "\"equilibrum\""));
  EXPECT_NE(e.find("checks.required: unknown check group 'equilibrum'"), std::string::npos) << e;
}

TEST(Profile, UnknownKeysAndSectionsAreErrors) {
  EXPECT_NE(error_of(replaced(kSmoke, "[checks]\n", "[checks]\nrequird = []\n")).find("checks.requird: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(kSmoke, "[accuracy]", "[acuracy]")).find("acuracy: unknown key"), std::string::npos);
}

TEST(Profile, ACaseListedTwiceIsAnError) {
  const std::string e = error_of(
      replaced(kSmoke, "\"cases/turgor/tissue/apple_mini_turgor_quick.toml\"]",
               "\"cases/turgor/tissue/apple_mini_turgor_quick.toml\", \"cases/turgor/tissue/./apple_mini_turgor_quick.toml\"]"));
  EXPECT_NE(e.find("cases.list: case cases/turgor/tissue/./apple_mini_turgor_quick.toml listed twice"), std::string::npos) << e;
}

TEST(Profile, MissingFilesAndBadValuesAreErrors) {
  EXPECT_NE(error_of(replaced(kSmoke, "apple_x06_turgor_coarse", "apple_x07_turgor_coarse")).find("cases.list: case"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(kSmoke, "bench/accuracy/smoke.toml", "bench/accuracy/nope.toml"))
                .find("accuracy.study: file bench/accuracy/nope.toml not found"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(kSmoke, "lowest_state = 0.3", "lowest_state = 1.5")).find("cases.lowest_state"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(kSmoke, "\"prescribed_moisture\"", "\"prescribed\"")).find("checks.judged_reading"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(kSmoke, "list = [\"cases/turgor/single_cell/apple_x06_turgor_coarse.toml\", "
                                      "\"cases/turgor/tissue/apple_mini_turgor_quick.toml\"]",
                              "list = []"))
                .find("cases.list: missing or empty"),
            std::string::npos);
  EXPECT_EQ(error_of(kSmoke), "");
}

// The list a required group is checked against is the groups the checks
// record: a unit's new group that is not in it could never be required.
TEST(Profile, CheckGroupsNameEveryGroupTheChecksRecord) {
  using namespace validation;
  auto run_of = [](const std::string& name, const std::string& reading) {
    CaseRun c;
    c.name = name, c.material = "apple", c.scene = "tissue", c.variant = "dense", c.resolution = "quick";
    c.reading = reading;
    c.expected_states = 2;
    for (double x : {1.0, 0.3}) {
      StateRow r;
      r.x_nominal = r.x_measured = x;
      r.A = r.iA = 1 - 0.5 * (1 - x);
      r.P = r.iP = r.D = r.iD = r.R = r.iR = r.EL = r.iEL = r.C = r.iC = 1;
      r.equilibrium = true;
      r.stop_reason = "equilibrium";
      r.cell_consistency = {0.001};
      r.cell_nearest_ratio = {0.8};
      c.states.push_back(r);
    }
    return c;
  };
  const Reference ref = load_reference(test::source_path("reference_data"));
  std::set<std::string> recorded;
  for (const std::string judged : {"turgor_controlled", "prescribed_moisture"}) {
    CheckConfig cfg;
    cfg.judged_reading = judged;
    for (const auto& r : run_checks({run_of("apple_dense_quick", judged)}, ref, cfg)) recorded.insert(r.group);
  }
  const auto& known = check_groups();
  for (const auto& g : recorded) EXPECT_NE(std::find(known.begin(), known.end(), g), known.end()) << g;
  for (const auto& g : known) EXPECT_TRUE(recorded.count(g)) << g << " is listed but no check records it";
}

}  // namespace
}  // namespace drycell
