#pragma once
// Shared helpers of the DryCell unit tests: materials from cases/, set-up
// states with the same preparation run_scene does, deterministic perturbations
// and force sums.
#include <Eigen/Core>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "driver/run.hpp"
#include "io/scene.hpp"
#include "model/drying.hpp"
#include "model/geometry.hpp"
#include "model/measure.hpp"
#include "model/registry.hpp"
#include "model/simulation.hpp"

#ifndef DRYCELL_SOURCE_DIR
#error "DRYCELL_SOURCE_DIR must be defined by tests/CMakeLists.txt"
#endif
#ifndef DRYCELL_BINARY
#error "DRYCELL_BINARY must be defined by tests/CMakeLists.txt"
#endif

namespace drycell::test {

inline std::string source_path(const std::string& rel) { return std::string(DRYCELL_SOURCE_DIR) + "/" + rel; }

inline const Material& apple() {
  static const Material m = load_material(source_path("cases/materials/apple.toml"));
  return m;
}
inline const Material& grape() {
  static const Material m = load_material(source_path("cases/materials/grape.toml"));
  return m;
}

// build_state (which also sets D_setup, the set-up mean diameter) plus the
// cell geometry run_scene refreshes before the first state.
inline State make_state(const Material& m, int per_side, std::vector<int> rows = {1}) {
  Layout lay;
  lay.per_side = per_side;
  lay.row_counts = std::move(rows);
  State s = build_state(m, lay);
  update_cell_geometry(s);
  return s;
}

// A path under the system temp dir that is this process's and this test's
// own: ctest -j runs tests side by side, and make test beside make sanitize.
inline std::filesystem::path temp_path(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "none";
  const std::filesystem::path n(name);  // the suffix goes before an extension: a .toml stays one
  return std::filesystem::temp_directory_path() /
         (n.stem().string() + "_" + std::to_string(getpid()) + "_" + test + n.extension().string());
}

// An empty folder of temp_path(name) (what was there is removed).
inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  const auto dir = temp_path(name);
  std::filesystem::remove_all(dir);
  return dir;
}

// run_scene into a fresh temporary folder `dir` (left in place for reading).
inline SweepResult run_scene_in(const Scene& sc, const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  return run_scene(sc, opt);
}

// A number for RecordProperty / messages, in scientific notation.
// A sweep table without its wall-time column (the only column two runs of
// the same sweep differ in).
inline std::string sweep_without_wall_time(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::string line, out;
  int col = -1;
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (col < 0) col = static_cast<int>(std::find(cells.begin(), cells.end(), "wall_time_s") - cells.begin());
    for (size_t k = 0; k < cells.size(); ++k)
      if (static_cast<int>(k) != col) out += cells[k] + ",";
    out += "\n";
  }
  return out;
}

inline std::string sci(double v) {
  std::ostringstream o;
  o.precision(3);
  o << std::scientific << v;
  return o.str();
}

// Deterministic uniform numbers in [-1, 1) (splitmix64: the same sequence with
// every compiler and standard library, unlike std::uniform_real_distribution).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  double uniform() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
  }

 private:
  std::uint64_t s_;
};

// Random displacements up to dx_max in each component and random velocities
// up to v_max in each component.
inline void perturb(State& s, std::uint64_t seed, double dx_max, double v_max) {
  Rng r(seed);
  for (int i = 0; i < s.p.size(); ++i) {
    s.p.x(0, i) += dx_max * r.uniform();
    s.p.x(1, i) += dx_max * r.uniform();
    s.p.v(0, i) = v_max * r.uniform();
    s.p.v(1, i) = v_max * r.uniform();
  }
}

// Fluid 2-D densities scaled by 1 + amp * U(-1, 1).
inline void perturb_density(State& s, std::uint64_t seed, double amp) {
  Rng r(seed);
  for (int i = 0; i < s.p.size(); ++i)
    if (s.p.is_fluid(i)) s.p.rho2d[i] *= 1.0 + amp * r.uniform();
}

inline Eigen::Vector2d total_force(const State& s) { return s.p.f.rowwise().sum(); }
inline double sum_abs_force(const State& s) { return s.p.f.colwise().norm().sum(); }

// Translate every particle of one cell.
inline void shift_cell(State& s, int cell, const Eigen::Vector2d& d) {
  for (int i = 0; i < s.p.size(); ++i)
    if (s.p.cell[i] == cell) s.p.x.col(i) += d;
}

// Lay the wall ring of `cell` out as a slot: two straight rows x0 apart along
// x, `gap` apart in y, closed by one particle at each end. Particles facing
// across the slot are non-bonded (ring gap >= 2) and closer than r0_ww = x0
// when gap < x0, which is what wall-wall repulsion acts on. Needs n_w = 36.
inline void make_slot(State& s, int cell, double gap) {
  const Cell& c = s.cells[cell];
  const double x0 = s.c.x0;
  const int row = (c.wall_count - 2) / 2;  // 17 for n_w = 36
  const double half = 0.5 * (row - 1) * x0;
  int at = c.wall_begin;
  for (int k = 0; k < row; ++k) s.p.x.col(at++) = Eigen::Vector2d(-half + k * x0, -0.5 * gap);
  s.p.x.col(at++) = Eigen::Vector2d(half + 0.45 * x0, 0.0);
  for (int k = row - 1; k >= 0; --k) s.p.x.col(at++) = Eigen::Vector2d(-half + k * x0, 0.5 * gap);
  s.p.x.col(at++) = Eigen::Vector2d(-half - 0.45 * x0, 0.0);
}

// Smallest and largest distance over the listed pairs of a family (for
// checking that a test state exercises the band it means to).
inline std::pair<double, double> pair_range(const State& s, const Neighbours& nb, Family f) {
  double lo = 1e300, hi = 0;
  for (int i = 0; i < s.p.size(); ++i)
    for (const int* q = nb.begin(f, i); q != nb.end(f, i); ++q) {
      const double r = (s.p.x.col(i) - s.p.x.col(*q)).norm();
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
  return {lo, hi};
}

// The effect and the registry's dependencies it needs, in registry order.
inline std::vector<std::string> with_dependencies(const std::string& effect) {
  std::vector<std::string> todo{effect}, out;
  for (size_t k = 0; k < todo.size(); ++k)
    for (const auto& d : find_effect(todo[k])->requires_)
      if (std::find(todo.begin(), todo.end(), d) == todo.end()) todo.push_back(d);
  for (const auto& e : effect_registry())
    if (std::find(todo.begin(), todo.end(), e.name) != todo.end()) out.push_back(e.name);
  return out;
}

// A state on which one effect exerts forces, and the effect list (with the
// registry's dependencies) that evaluates it alone. Coarse resolution: 6 wall
// particles a side (x0 = 12.5 um for apple).
struct Scenario {
  std::string effect;
  std::vector<std::string> list;
  State state;
};

inline Scenario scenario(const std::string& effect, std::uint64_t seed) {
  Scenario sc;
  sc.effect = effect;
  sc.list = with_dependencies(effect);
  const bool tissue = find_effect(effect)->group == EffectGroup::Tissue;
  State s = tissue ? make_state(apple(), 6, {2, 1}) : make_state(apple(), 6, {1});
  const double x0 = s.c.x0;
  if (effect == "wall_contraction") {
    record_fresh_reference(s);  // L'0 = set-up lengths
    for (Cell& c : s.cells) c.x_over_x0 = 0.6;
  }
  if (effect == "fluid_cohesion")
    for (Cell& c : s.cells) c.x_over_x0 = 0.6;  // it acts in dried cells only
  if (effect == "wall_wall_repulsion") {
    make_slot(s, 0, 0.8 * x0);
    perturb(s, seed, 0.05 * x0, 0.01);
  } else if (effect == "cell_cell_repulsion" || effect == "cell_cell_repulsion_segment") {
    // Cell 2 (upper row) pushed down: its walls come 0.3 Tp closer to cells 0
    // and 1 along the shared-edge normals (sin 60 * 0.35 Tp).
    shift_cell(s, 2, Eigen::Vector2d(0.0, -0.35 * s.mat.Tp));
    perturb(s, seed, 0.05 * x0, 0.01);
  } else if (effect == "wall_fluid_repulsion" || effect == "wall_fluid_attraction") {
    // The set-up keeps the fluid a full x0 = r0_wf from the wall lines, at the
    // edge of the repulsion band: draw the wall 0.3 x0 in towards the centre
    // so many wall-fluid pairs sit inside it (and others in the attraction band).
    for (Cell& c : s.cells) {
      const Eigen::Vector2d ctr = s.p.x.middleCols(c.wall_begin, c.wall_count).rowwise().mean();
      const double apothem = 0.25 * std::sqrt(3.0) * s.mat.D0;
      const double k = 1.0 - 0.3 * x0 / apothem;
      for (int e = 0; e < c.wall_count; ++e) s.p.x.col(c.wall(e)) = ctr + k * (s.p.x.col(c.wall(e)) - ctr);
    }
    perturb(s, seed, 0.1 * x0, 0.01);
  } else if (effect == "cell_height_reaction") {
    // Walls contracted to lambda about 0.85, where the height moves with the
    // wall (its slope is 0 at lambda = 1), and the fluid at uneven densities.
    for (Cell& c : s.cells) {
      const Eigen::Vector2d ctr = s.p.x.middleCols(c.wall_begin, c.wall_count).rowwise().mean();
      for (int e = 0; e < c.wall_count; ++e) s.p.x.col(c.wall(e)) = ctr + 0.85 * (s.p.x.col(c.wall(e)) - ctr);
    }
    perturb(s, seed, 0.1 * x0, 0.01);
  } else {
    perturb(s, seed, 0.15 * x0, 0.01);
  }
  if (effect == "pressure_force" || effect == "viscous_force" || effect == "artificial_stress" ||
      effect == "cell_height_reaction")
    perturb_density(s, seed + 1, 0.01);
  sc.state = std::move(s);
  return sc;
}

}  // namespace drycell::test
