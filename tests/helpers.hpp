#pragma once
// Shared helpers of the DryCell unit tests: materials from cases/, set-up
// states with the same preparation run_scene does, deterministic perturbations
// and force sums.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "io/scene.hpp"
#include "model/geometry.hpp"
#include "model/measure.hpp"
#include "model/simulation.hpp"

#ifndef DRYCELL_SOURCE_DIR
#error "DRYCELL_SOURCE_DIR must be defined by tests/CMakeLists.txt"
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

// build_state plus what run_scene adds before the first state: cell geometry
// and the set-up mean diameter D_setup that smoothing_length divides by.
inline State make_state(const Material& m, int per_side, std::vector<int> rows = {1}) {
  Layout lay;
  lay.per_side = per_side;
  lay.row_counts = std::move(rows);
  State s = build_state(m, lay);
  update_cell_geometry(s);
  s.D_setup = 0;
  for (const auto& c : s.cells) s.D_setup += std::sqrt(4.0 * c.area / M_PI) / s.cells.size();
  return s;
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

}  // namespace drycell::test
