// The accuracy-cost study's input checks: a malformed study file is an error
// naming the file, the key and the reason (validation/accuracy/accuracy_study.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "validation/accuracy/accuracy_study.hpp"
#include "case_text.hpp"
#include "helpers.hpp"

namespace drycell {
namespace {
namespace fs = std::filesystem;

fs::path write_study(const std::string& text) {
  const fs::path p = drycell::test::temp_path("drycell_study_test.toml");
  std::ofstream(p) << text;
  return p;
}

const char* kGood = R"([study]
name = "t"
[[scene]]
key = "apple_cell"
case = "cases/turgor/single_cell/apple_x06_turgor_coarse.toml"
resolutions = [4, 5, 6]
base_resolution = 5
)";

std::string error_of(const std::string& text) {
  try {
    accuracy::load_study(write_study(text).string());
  } catch (const CaseError& e) {
    return e.key + ": " + e.reason;
  }
  return "";
}

TEST(AccuracyStudy, GoodFileLoads) {
  const auto s = accuracy::load_study(write_study(kGood).string());
  ASSERT_EQ(s.scenes.size(), 1u);
  EXPECT_EQ(s.scenes[0].resolutions.back(), 6);  // the reference
  EXPECT_DOUBLE_EQ(s.scenes[0].dt_factor, 0.8);
  EXPECT_TRUE(s.scenes[0].settles.empty());
  const auto f = accuracy::load_study(write_study(std::string(kGood) + "settles = [\"fast\"]\n").string());
  ASSERT_EQ(f.scenes[0].settles.size(), 1u);
  EXPECT_EQ(f.scenes[0].settles[0], "fast");
}

TEST(AccuracyStudy, BadInputNamesKeyAndReason) {
  const std::string good = kGood;
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_EQ(error_of(edit("resolutions = [4, 5, 6]", "resolutions = [4, 6]")),
            "scene[0].resolutions: a convergence order needs at least 3 resolutions");
  EXPECT_EQ(error_of(edit("base_resolution = 5", "base_resolution = 7")),
            "scene[0].base_resolution: must be one of the resolutions");
  EXPECT_NE(error_of(edit("base_resolution = 5", "base_resolution = 5\ndt_factors = [1.5]")).find("dt_factors"),
            std::string::npos);
  EXPECT_NE(error_of(edit("base_resolution = 5", "base_resolution = 5\nresoluton = 3")).find("resoluton"),
            std::string::npos);
  EXPECT_EQ(error_of(edit("base_resolution = 5", "base_resolution = 5\nsettles = [\"quick\"]")),
            "scene[0].settles: unknown settle mode 'quick' (the ladder runs in \"dynamics\"; extra: fast)");
  EXPECT_EQ(error_of(good + "[extra]\nx = 1\n"), "extra: unknown key");
  EXPECT_EQ(error_of("[study]\nname = \"t\"\n"), "scene: at least one [[scene]] is needed");
}

// Every variant case the study writes loads, with the root and runs folder
// given as relative paths (make validate passes absolute ones): the K-scaled
// material was once written as a relative path that the loader then read
// from the case file's own folder ("material file 'R/cases/R/cases/..' not found").
TEST(AccuracyStudy, VariantCasesLoadUnderARelativeRoot) {
  const fs::path runs = test::fresh_temp_dir("drycell_accuracy_relative");
  const auto spec = accuracy::load_study(write_study(std::string(kGood) + "K_factors = [0.5, 2.0]\n").string());
  accuracy::StudyOptions opt;
  opt.root = fs::relative(test::source_path("."), fs::current_path()).string();
  opt.runs_dir = fs::relative(runs, fs::current_path()).string();
  ASSERT_TRUE(fs::path(opt.root).is_relative());
  const auto vs = accuracy::write_variant_cases(spec, opt);
  int scaled = 0;
  for (const auto& v : vs) {
    const std::string path = opt.root + "/" + v.run.case_file;
    EXPECT_NO_THROW(load_scene(path)) << path;
    scaled += v.K_factor != 1.0 ? 1 : 0;
  }
  EXPECT_EQ(scaled, 2);
}

}  // namespace
}  // namespace drycell

namespace drycell {
namespace {
// Errors are measured at the driest state the reference reached at
// equilibrium, and the summary says so when its last state did not: at a
// state that went unstable every error would be NaN and the table would say
// nothing met any target, silently.
TEST(AccuracyStudy, ErrorsAtTheReferencesDriestUsableState) {
  accuracy::StudySpec spec;
  spec.name = "t";
  spec.scenes.push_back({});
  spec.scenes[0].key = "cell";
  auto variant = [](int res, bool reference, double A03, bool stable03) {
    accuracy::Variant v;
    v.scene = "cell", v.ladder = "resolution", v.resolution = res, v.dt_factor = 0.8, v.reference = reference;
    v.run.name = "cell_k" + std::to_string(res);
    for (double x : {1.0, 0.6, 0.3}) {
      validation::StateRow r;
      r.x_nominal = r.x_measured = x;
      r.A = x == 1.0 ? 1.0 : x == 0.6 ? 0.7 + 0.1 / res : A03;
      r.equilibrium = x > 0.5 || stable03;
      r.stop_reason = r.equilibrium ? "equilibrium" : "unstable";
      v.run.states.push_back(r);
    }
    return v;
  };
  const std::vector<accuracy::Variant> vs = {variant(4, false, 0.5, true), variant(6, false, 0.5, true),
                                             variant(12, true, NAN, false)};
  const fs::path out = test::fresh_temp_dir("drycell_accuracy_tables");
  accuracy::write_study_tables(spec, vs, out.string());
  const std::string md = test::read_text(out / "accuracy_summary.md");
  EXPECT_NE(md.find("errors are measured at X/X0 0.6"), std::string::npos) << md;
  const std::string cost = test::read_text(out / "accuracy_cost.csv");
  // The 4 a side run's A/A0 error at 0.6: (0.7 + 0.1/4) - (0.7 + 0.1/12).
  EXPECT_NE(cost.find(",0.6,0.0166667"), std::string::npos) << cost;
  // A reference with no state at equilibrium: said so, and every run's row
  // (its cost) still written, with no errors.
  auto none = vs;
  for (auto& st : none[2].run.states) st.equilibrium = false, st.stop_reason = "max_time";
  accuracy::write_study_tables(spec, none, out.string());
  EXPECT_NE(test::read_text(out / "accuracy_summary.md").find("reached no state at equilibrium"), std::string::npos);
  const std::string rows = test::read_text(out / "accuracy_cost.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 4) << rows;  // header and three runs
  fs::remove_all(out);
}
}  // namespace
}  // namespace drycell
