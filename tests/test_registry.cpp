// The effect registry (model/registry.cpp) is what tests, benchmarks, the
// `drycell effects` listing and docs/case-files.md take their groupings
// from, so each row must say true things about its effect: its name, whether
// it has an energy, the keys it reads; and the doc's table must be the rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "helpers.hpp"
#include "model/registry.hpp"

namespace drycell {
namespace {

std::string read(const std::string& rel) {
  std::ifstream f(test::source_path(rel));
  std::ostringstream o;
  o << f.rdbuf();
  return o.str();
}

TEST(Registry, EveryRowNamesItsEffect) {
  ASSERT_FALSE(effect_registry().empty());
  for (const auto& row : effect_registry()) EXPECT_EQ(row.make()->name(), row.name);
}

// has_energy against the effect itself, evaluated on a small perturbed tissue.
TEST(Registry, EnergyFlagIsTheEffects) {
  State s = test::make_state(test::apple(), 6, {2, 1});
  test::perturb(s, 77, 0.1 * s.c.x0, 0.01);
  int with_energy = 0;
  for (const auto& row : effect_registry()) {
    Simulation sim(s, test::with_dependencies(row.name));
    sim.compute_rates(2e-9);
    EXPECT_EQ(sim.effect(row.name)->energy(sim.state(), sim.neighbours()).has_value(), row.has_energy) << row.name;
    with_energy += row.has_energy ? 1 : 0;
  }
  EXPECT_GT(with_energy, 0);
}

// The keys a row names exist (docs/case-files.md documents every case and
// material key), and every material field an effect reads directly
// (s.mat.<key> in its file) is among them.
TEST(Registry, KeysAreTheOnesTheEffectReads) {
  std::string doc = read("docs/case-files.md");
  const size_t table = doc.find("| effect | group |");
  ASSERT_NE(table, std::string::npos);
  doc.erase(table, doc.find("\n\n", table) - table);  // the keys as documented, not as the table repeats them
  const std::string material = read("cases/materials/apple.toml");
  for (const auto& row : effect_registry()) {
    for (const auto& k : row.keys)
      EXPECT_TRUE(std::regex_search(doc, std::regex("[ `(,\n]" + k + "[ `),\n]"))) << row.name << " names '" << k << "'";
    const std::string src = read("model/effects/" + row.name + ".cpp");
    ASSERT_FALSE(src.empty()) << row.name;
    const std::regex field(R"(s\.mat\.([A-Za-z_0-9]+))");
    for (auto it = std::sregex_iterator(src.begin(), src.end(), field); it != std::sregex_iterator(); ++it) {
      const std::string k = (*it)[1];
      if (!std::regex_search(material, std::regex("(^|\n)" + k + " *="))) continue;  // not a file key
      EXPECT_NE(std::find(row.keys.begin(), row.keys.end(), k), row.keys.end()) << row.name << " reads " << k;
    }
  }
}

// docs/case-files.md's effects table is effects_markdown(), character for
// character: a row added, renamed or regrouped shows here.
TEST(Registry, DocTableIsTheRegistry) {
  const std::string doc = read("docs/case-files.md");
  const std::string head = "| effect | group |";
  const size_t a = doc.find(head);
  ASSERT_NE(a, std::string::npos) << "docs/case-files.md has no effects table";
  const size_t b = doc.find("\n\n", a);
  EXPECT_EQ(doc.substr(a, b - a + 1), effects_markdown())
      << "regenerate the table: build/app/drycell effects --markdown";
}

// Groups and force kinds as the benchmarks and property tests use them.
TEST(Registry, GroupsHoldTheirEffects) {
  EXPECT_EQ(effects_in(EffectGroup::Tissue), (std::vector<std::string>{"pectin", "cell_cell_repulsion", "cell_cell_repulsion_segment"}));
  std::set<std::string> seen;
  for (auto g : {EffectGroup::Fluid, EffectGroup::Wall, EffectGroup::Geometry, EffectGroup::Drying,
                 EffectGroup::Tissue, EffectGroup::Numerics})
    for (const auto& n : effects_in(g)) EXPECT_TRUE(seen.insert(n).second) << n << " in two groups";
  EXPECT_EQ(seen.size(), effect_registry().size());
}

}  // namespace
}  // namespace drycell
