// Golden reference files (tests/golden/, the way LAMMPS freezes its force
// styles): for every effect of the registry, what it computes on one fixed
// state; and a short whole run of the mini tissue. Compared at 1 and 2
// threads. Tolerance: none, bitwise, on the platform the files were written
// on (tests/golden/PLATFORM; elsewhere libm's last bits may differ, and the
// comparison is to 1e-10 of each column's scale: tests/golden_compare.hpp,
// tests/golden/README.md). The loops sum in a fixed order whatever
// the thread count, and the build has no -ffast-math and no FMA contraction
// (-ffp-contract=off, CMakeLists.txt), so the same source gives the same bits; any
// difference is a change of the arithmetic, which is what these tests are
// for. A deliberate change regenerates the files (tests/golden/README.md):
//   DRYCELL_REGENERATE_GOLDEN=1 build/tests/drycell_tests --gtest_filter='*Golden*'
#include <gtest/gtest.h>
#include <omp.h>

#include <cinttypes>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "case_text.hpp"
#include "golden_compare.hpp"
#include "helpers.hpp"
#include "io/atomic_file.hpp"
#include "model/drying.hpp"
#include "model/registry.hpp"

namespace drycell {
namespace {
namespace fs = std::filesystem;

fs::path golden_dir() { return fs::path(DRYCELL_SOURCE_DIR) / "tests" / "golden"; }
bool regenerate() { return std::getenv("DRYCELL_REGENERATE_GOLDEN") != nullptr; }

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// Every bit of the fields an effect can write, in index order.
std::uint64_t state_hash(const State& s) {
  std::uint64_t h = fnv1a64("");
  auto add = [&](const double* d, long n) {
    h = fnv1a64(std::string_view(reinterpret_cast<const char*>(d), static_cast<size_t>(n) * sizeof(double)), h);
  };
  const Particles& p = s.p;
  add(p.x.data(), p.x.size()), add(p.v.data(), p.v.size()), add(p.f.data(), p.f.size());
  add(p.mass.data(), p.mass.size()), add(p.rho2d.data(), p.rho2d.size()), add(p.rho.data(), p.rho.size());
  add(p.pressure.data(), p.pressure.size()), add(p.drho2d.data(), p.drho2d.size()), add(p.dmass.data(), p.dmass.size());
  for (const Cell& c : s.cells) add(&c.Z, 1), add(&c.dZdt, 1), add(&c.P_T, 1);
  add(&s.h, 1);
  return h;
}

// The file's text: a hash of every value, per-cell sums, and every 37th
// particle in full (to say where and by how much a changed file differs).
std::string describe(const State& s, const std::string& head, const std::string& energy) {
  std::ostringstream o;
  char hash[24];
  std::snprintf(hash, sizeof hash, "%016" PRIx64, state_hash(s));
  o << head << "particles " << s.p.size() << " cells " << s.cells.size() << " h " << g17(s.h) << "\n";
  o << "energy " << energy << "\nhash " << hash << "\n";
  o << "# cell Z sum_fx sum_fy sum_drho2d sum_dmass sum_mass\n";
  for (size_t k = 0; k < s.cells.size(); ++k) {
    double fx = 0, fy = 0, dr = 0, dm = 0, m = 0;
    for (int i = 0; i < s.p.size(); ++i)
      if (s.p.cell[i] == static_cast<int>(k))
        fx += s.p.f(0, i), fy += s.p.f(1, i), dr += s.p.drho2d[i], dm += s.p.dmass[i], m += s.p.mass[i];
    o << "cell " << k << " " << g17(s.cells[k].Z) << " " << g17(fx) << " " << g17(fy) << " " << g17(dr) << " "
      << g17(dm) << " " << g17(m) << "\n";
  }
  o << "# particle x y fx fy drho2d dmass pressure mass\n";
  for (int i = 0; i < s.p.size(); i += 37)
    o << "p " << i << " " << g17(s.p.x(0, i)) << " " << g17(s.p.x(1, i)) << " " << g17(s.p.f(0, i)) << " "
      << g17(s.p.f(1, i)) << " " << g17(s.p.drho2d[i]) << " " << g17(s.p.dmass[i]) << " " << g17(s.p.pressure[i])
      << " " << g17(s.p.mass[i]) << "\n";
  return o.str();
}

// describe()'s per-cell sums (cell k Z fx fy drho2d dmass mass) judged off
// the platform against the particles' columns they sum (p i x y fx fy drho2d
// dmass pressure mass).
const std::map<test::golden_detail::Column, test::golden_detail::Column> kSumsScale = {
    {{"cell", 3}, {"p", 4}}, {{"cell", 4}, {"p", 5}}, {{"cell", 5}, {"p", 6}}, {{"cell", 6}, {"p", 7}},
    {{"cell", 7}, {"p", 9}}};

// Regenerate (with tests/golden/PLATFORM, what they were written on), or
// compare: bitwise on that platform, to a stated tolerance elsewhere
// (tests/golden_compare.hpp), and say which.
void check_golden(const std::string& name, const std::string& now, int threads) {
  const fs::path file = golden_dir() / name;
  const fs::path platform = golden_dir() / "PLATFORM";
  if (regenerate() && threads == 1) {  // written at 1 thread, then compared at 2
    fs::create_directories(file.parent_path());
    test::write_text(file, now);
    test::write_text(platform, test::golden_platform());
    return;
  }
  ASSERT_TRUE(fs::exists(file)) << file << " missing: regenerate (tests/golden/README.md)";
  ASSERT_TRUE(fs::exists(platform)) << platform << " missing: regenerate (tests/golden/README.md)";
  const std::string written_on = test::read_text(platform), here = test::golden_platform();
  const auto r = test::compare_golden(file.string(), test::read_text(file), now, written_on == here, kSumsScale);
  ASSERT_TRUE(r.accepted) << r.message << " at " << threads << " thread(s)"
                          << (r.bitwise ? "" : "\nwritten on:\n" + written_on + "this build:\n" + here);
  if (!r.bitwise) {
    ::testing::Test::RecordProperty("golden_comparison", r.message);
    std::printf("[golden] %s: %s\n", name.c_str(), r.message.c_str());
  }
}

// The one fixed state every effect is evaluated on: six apple cells at 12
// wall particles a side (2274 particles, above the thresholds where the
// loops go parallel) with something for every effect to act on: cell 0 laid
// out as a slot (its facing walls within r0_ww: wall-wall repulsion), cell 1's
// wall drawn 0.3 x0 in (fluid inside the wall-fluid bands), cell 4 pushed
// 0.35 Tp down onto cells 1 and 2 (cell-cell contact), a fresh reference and
// X/X0 = 0.8 (contraction, wall drying, moisture removal), then positions,
// velocities and densities perturbed.
State golden_state() {
  State s = test::make_state(test::apple(), 12, {3, 3});
  const double x0 = s.c.x0;
  s.c.relaxation_time = 1e-5;
  record_fresh_reference(s);
  for (Cell& c : s.cells) c.x_over_x0 = 0.8;
  test::make_slot(s, 0, 0.8 * x0);
  {
    Cell& c = s.cells[1];
    const Eigen::Vector2d ctr = s.p.x.middleCols(c.wall_begin, c.wall_count).rowwise().mean();
    const double k = 1.0 - 0.3 * x0 / (0.25 * std::sqrt(3.0) * s.mat.D0);
    for (int e = 0; e < c.wall_count; ++e) s.p.x.col(c.wall(e)) = ctr + k * (s.p.x.col(c.wall(e)) - ctr);
  }
  test::shift_cell(s, 4, Eigen::Vector2d(0.0, -0.35 * s.mat.Tp));
  test::perturb(s, 20261216, 0.05 * x0, 0.01);
  test::perturb_density(s, 20261217, 0.01);
  return s;
}

// The effect and the registry's dependencies it needs, in registry order.
std::vector<std::string> with_dependencies(const std::string& effect) {
  std::vector<std::string> todo{effect}, out;
  while (!todo.empty()) {
    const std::string n = todo.back();
    todo.pop_back();
    if (std::find(out.begin(), out.end(), n) != out.end()) continue;
    out.push_back(n);
    for (const auto& d : find_effect(n)->requires_) todo.push_back(d);
  }
  std::vector<std::string> ordered;
  for (const auto& e : effect_registry())
    if (std::find(out.begin(), out.end(), e.name) != out.end()) ordered.push_back(e.name);
  return ordered;
}

class GoldenEffect : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenEffect, SameBitsAtOneAndTwoThreads) {
  const std::string name = GetParam();
  const auto list = with_dependencies(name);
  ASSERT_EQ(check_effect_list(list), "");
  const State start = golden_state();
  ASSERT_GT(start.p.size(), 2000);
  std::string head = "# DryCell golden: effect " + name + " on the fixed state of tests/test_golden.cpp; list";
  for (const auto& e : list) head += " " + e;
  head += "\n# regenerate: DRYCELL_REGENERATE_GOLDEN=1 build/tests/drycell_tests --gtest_filter='*Golden*'\n";
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Simulation sim(start, list);
    sim.compute_rates(2e-9);
    const State& s = sim.state();
    const auto e = sim.effect(name)->energy(s, sim.neighbours());
    // Not vacuous: the effect changed something on this state.
    const double moved = s.p.f.cwiseAbs().sum() + s.p.drho2d.cwiseAbs().sum() + s.p.dmass.cwiseAbs().sum() +
                         std::abs(s.h - start.h) + (s.p.mass - start.p.mass).cwiseAbs().sum() +
                         std::abs(s.cells[0].Z - start.cells[0].Z) + (s.p.pressure - start.p.pressure).cwiseAbs().sum();
    EXPECT_GT(moved, 0.0) << name << " computes nothing on the golden state";
    check_golden("effects/" + name + ".txt", describe(s, head, e ? g17(*e) : "none"), threads);
  }
  omp_set_num_threads(omp_get_num_procs());
  if (regenerate()) GTEST_SKIP() << "wrote " << (golden_dir() / "effects" / (name + ".txt"));
}

std::vector<std::string> registry_names() {
  std::vector<std::string> n;
  for (const auto& e : effect_registry()) n.push_back(e.name);
  return n;
}

INSTANTIATE_TEST_SUITE_P(Registry, GoldenEffect, ::testing::ValuesIn(registry_names()),
                         [](const auto& info) { return info.param; });

// A whole short run of a library tissue: the 20 % porous apple tissue (32
// cells at 6 a side, over 2000 particles: parallel) through the sweep's state
// loop for 300 steps, every listed effect, the guard and the detector: of its
// fresh state (x = 1), or of a dried state x from the set-up state taken as
// the fresh reference (the dried effects and the drying ramp running).
void golden_run(const std::string& case_file, const std::string& golden, double x = 1.0,
                const std::function<void(Scene&)>& change = {}) {
  Scene sc = load_scene(test::source_path(case_file));
  if (change) change(sc);
  sc.run.max_steps = 300;
  // The physical dynamics, whatever path the library case settles by (D31):
  // this file pins the equations, not the settle mode.
  sc.fast_settle = false;
  const std::string what = x < 1.0 ? "ramp to X/X0 = " + std::to_string(x).substr(0, 3) + " from the set-up state"
                                    : std::string("fresh state");
  const std::string head = "# DryCell golden: " + case_file + ", " + what +
                           ", 300 steps (tests/test_golden.cpp)\n"
                           "# regenerate: DRYCELL_REGENERATE_GOLDEN=1 build/tests/drycell_tests --gtest_filter='*Golden*'\n";
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    State start = scene_start_state(sc);
    double mass0 = 0;
    for (int i = 0; i < start.p.size(); ++i)
      if (start.p.is_fluid(i)) mass0 += start.p.mass[i];
    DryingControl dry = sc.drying;
    if (x < 1.0) record_fresh_reference(start);
    else dry.ramp_time = 0;  // as run_scene runs a fresh state
    Simulation sim(std::move(start), x < 1.0 ? sc.effects_dried : sc.effects_fresh);
    const StateResult r = run_state(sim, 1.0, x, dry, sc.run, nullptr);
    ASSERT_EQ(r.steps, 300);
    if (x < 1.0) {  // the file covers the drying: water left and the dried effects ran
      EXPECT_LT(r.final.fluid_mass, mass0 * (1 - 1e-3));
      EXPECT_LT(sim.state().cells[0].x_over_x0, 1.0);
    }
    ASSERT_GT(sim.state().p.size(), 2000);
    const MeanShape m = mean_shape(r.final);
    const std::string metrics = "steps " + std::to_string(r.steps) + " time " + g17(r.sim_time) + " dt_min " +
                                g17(r.dt_min) + " mean_A " + g17(m.A) + " mean_P " + g17(m.P) + " pressure " +
                                g17(r.final.mean_pressure) + " fluid_mass " + g17(r.final.fluid_mass) + "\n";
    check_golden(golden, describe(sim.state(), head + metrics, "none"), threads);
  }
  omp_set_num_threads(omp_get_num_procs());
  if (regenerate()) GTEST_SKIP() << "wrote " << (golden_dir() / golden);
}

// The turgor-controlled twin: the file this project has pinned since its
// first golden (the numbers unchanged when the library's default changed).
TEST(GoldenRun, PorousTissueThreeHundredSteps) {
  golden_run("cases/turgor/tissue/apple_porous20_turgor_quick.toml", "run_apple_porous20_300.txt");
}

// The turgor twin as the library ran it until 2026-12-22: per-particle
// osmosis (eq. A.18 as printed, D25) and the lagged density update (D24).
// The file pinned before the change, unchanged to the bit, so both options
// still compute what they did.
TEST(GoldenRun, PerParticleOsmosisThreeHundredSteps) {
  golden_run("cases/turgor/tissue/apple_porous20_turgor_quick.toml", "run_apple_porous20_particle_osmosis_300.txt", 1.0,
             [](Scene& sc) {
               sc.material.osmosis_pressure = Material::OsmosisPressure::Particle;
               sc.run.half_step_density = false;
             });
}

// The library's default reading (prescribed moisture, the half-step density
// update): its fresh state, and the first 300 steps of drying toward 0.8
// (moisture_removal and fluid_cohesion running).
TEST(GoldenRun, DefaultPorousTissueThreeHundredSteps) {
  golden_run("cases/tissue/apple_porous20_quick.toml", "run_apple_porous20_default_300.txt");
}
TEST(GoldenRun, DefaultPorousTissueDriesThreeHundredSteps) {
  golden_run("cases/tissue/apple_porous20_quick.toml", "run_apple_porous20_default_dry_300.txt", 0.8);
}

// The comparison itself, on a small file of the golden form: it must be able
// to refuse on both platforms and to accept a last-bit change only off the
// platform the files were written on.
const std::string kSmallGolden =
    "# DryCell golden: effect x\nparticles 3 cells 1 h 7.4999999999999993e-06\nenergy none\nhash c4f58892115316c8\n"
    "cell 0 1.5 2.0000000000000004e-06 -1.2e-22 0 1e-09\ncell 1 1.5 -3.1e-06 4.5e-12 0 1e-09\n";

std::string replaced(std::string t, const std::string& from, const std::string& to) {
  const auto at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? t : t.replace(at, from.size(), to);
}

TEST(GoldenCompare, SamePlatformIsBitwise) {
  EXPECT_TRUE(test::compare_golden("f", kSmallGolden, kSmallGolden, true).accepted);
  // One unit in the last place of one force sum.
  const std::string last_bit = replaced(kSmallGolden, "2.0000000000000004e-06", "2.0000000000000008e-06");
  const auto r = test::compare_golden("f", kSmallGolden, last_bit, true);
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.message.find("f:5 differs"), std::string::npos) << r.message;
}

TEST(GoldenCompare, ForeignPlatformTakesTheLastBitsNotAChange) {
  // Last bits, a near-zero sum moved relative to itself but not to its column's
  // scale (4.5e-12), and the hash: accepted, and said to be not bitwise.
  std::string noise = replaced(kSmallGolden, "2.0000000000000004e-06", "2.0000000000000008e-06");
  noise = replaced(noise, "-1.2e-22", "-1.3e-22");
  noise = replaced(noise, "c4f58892115316c8", "0123456789abcdef");
  const auto ok = test::compare_golden("f", kSmallGolden, noise, false);
  EXPECT_TRUE(ok.accepted) << ok.message;
  EXPECT_FALSE(ok.bitwise);
  EXPECT_GT(ok.worst_relative, 0.0);
  EXPECT_NE(ok.message.find("not bitwise"), std::string::npos);
  // A change of the arithmetic (1e-6 relative) is still refused, naming the field.
  const auto changed = test::compare_golden("f", kSmallGolden, replaced(kSmallGolden, "-3.1e-06", "-3.1000031e-06"), false);
  EXPECT_FALSE(changed.accepted);
  EXPECT_NE(changed.message.find("f:6 field 4"), std::string::npos) << changed.message;
  // Per-cell sums that are cancellation residues (1e-20 against particle
  // forces of 1e-5): judged on their own column a last-bit change of the
  // forces fails them; judged against the forces they sum, it passes, and a
  // real change of a sum (1e-12) still does not.
  const std::string sums = "cell 0 1e-20 -2e-20\ncell 1 3e-20 1e-20\np 0 1e-05 -2e-05\np 1 2e-05 1e-05\n";
  const std::string noisy = replaced(sums, "cell 0 1e-20", "cell 0 1.1e-20");
  const std::map<test::golden_detail::Column, test::golden_detail::Column> by_force = {{{"cell", 2}, {"p", 2}},
                                                                                      {{"cell", 3}, {"p", 3}}};
  EXPECT_FALSE(test::compare_golden("f", sums, noisy, false).accepted);
  EXPECT_TRUE(test::compare_golden("f", sums, noisy, false, by_force).accepted);
  EXPECT_FALSE(test::compare_golden("f", sums, replaced(sums, "cell 0 1e-20", "cell 0 1e-12"), false, by_force).accepted);
  // So are a header line, a text field and a line count.
  EXPECT_FALSE(test::compare_golden("f", kSmallGolden, replaced(kSmallGolden, "effect x", "effect y"), false).accepted);
  EXPECT_FALSE(test::compare_golden("f", kSmallGolden, replaced(kSmallGolden, "energy none", "energy 0"), false).accepted);
  EXPECT_FALSE(test::compare_golden("f", kSmallGolden, kSmallGolden + "cell 2 1 1 1 1 1\n", false).accepted);
}

TEST(GoldenCompare, ThisBuildIsThePlatformTheFilesWereWrittenOn) {
  // Which comparison the golden tests make here (recorded, and SKIPPED with
  // both platforms named on a foreign one). What must hold everywhere: the
  // file names every item this build describes, in its order (a PLATFORM of
  // another format would make every machine foreign), and the libm probe is
  // a function of the machine, the same on a second call.
  const fs::path platform = golden_dir() / "PLATFORM";
  ASSERT_TRUE(fs::exists(platform));
  auto keys = [](const std::string& text) {
    std::vector<std::string> k;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) k.push_back(line.substr(0, line.find(' ')));
    return k;
  };
  EXPECT_EQ(keys(test::read_text(platform)), keys(test::golden_platform()));
  EXPECT_EQ(keys(test::golden_platform()),
            (std::vector<std::string>{"compiler", "libc", "eigen", "arch", "cpu_fma", "libm_probe"}));
  EXPECT_EQ(test::libm_probe(), test::libm_probe());
  const bool same = test::read_text(platform) == test::golden_platform();
  ::testing::Test::RecordProperty("golden_platform", same ? "reference (bitwise)" : "foreign (tolerance)");
  if (!same) GTEST_SKIP() << "written on:\n" << test::read_text(platform) << "this build:\n" << test::golden_platform();
}

}  // namespace
}  // namespace drycell
