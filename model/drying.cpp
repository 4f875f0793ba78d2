#include "drying.hpp"

#include <algorithm>
#include <cmath>

namespace drycell {

double turgor_at(const Material& m, const DryingControl& d, double x) {
  return m.P_T * std::pow(x, d.turgor_exponent);
}

namespace {
// Fresh: the material's osmotic potential. Dried, turgor-controlled: osmosis
// settles where P = P_T(X). Prescribed moisture lists no osmosis; Pi is kept
// at -P_T only so reports show one convention.
void set_turgor(State& s, const DryingControl& d, Cell& c) {
  c.P_T = turgor_at(s.mat, d, c.x_over_x0);
  c.Pi = c.x_over_x0 >= 1.0 ? s.mat.Pi : -c.P_T;
}
}  // namespace

void apply_dryness(State& s, const DryingControl& d, double x_from, double x_to, double t) {
  const double frac = d.ramp_time > 0 ? std::clamp(t / d.ramp_time, 0.0, 1.0) : 1.0;
  const double x = x_from + (x_to - x_from) * frac;
  const double rate = (d.ramp_time > 0 && t < d.ramp_time) ? (x_to - x_from) / d.ramp_time : 0.0;
  for (Cell& c : s.cells) {
    c.x_over_x0 = x;
    c.dx_dt = rate;
    set_turgor(s, d, c);
  }
}

double cell_density_ratio(const State& s, const Cell& c) {
  double sum = 0;
  for (int q = 0; q < c.fluid_count; ++q) sum += s.p.rho[c.fluid_begin + q];
  return c.fluid_count > 0 ? sum / (c.fluid_count * s.mat.rho0) : 1.0;
}

double cell_lowest_density_ratio(const State& s, const Cell& c) {
  double low = 1e30;
  for (int q = 0; q < c.fluid_count; ++q) low = std::min(low, s.p.rho[c.fluid_begin + q]);
  return c.fluid_count > 0 ? low / s.mat.rho0 : 1.0;
}

double cell_mean_pressure(const State& s, const Cell& c) {
  double sum = 0;
  for (int q = 0; q < c.fluid_count; ++q) sum += s.p.pressure[c.fluid_begin + q];
  return c.fluid_count > 0 ? sum / c.fluid_count : 0.0;
}

void pace_dryness(State& s, const DryingControl& d, double x_from, double x_to, double dt) {
  const double rate = d.ramp_time > 0 ? (x_to - x_from) / d.ramp_time : 0.0;
  for (Cell& c : s.cells) {
    const double left = x_to - c.x_over_x0;
    c.dx_dt = 0;
    if (left == 0 || rate == 0) {
      c.wait = 0;
    } else if (const double rho = cell_density_ratio(s, c); left < 0 && rho < d.density_floor) {
      if (c.wait == 0) c.wait_density_start = rho;
      c.wait += dt;  // only drying waits: water leaving a cell lowers its density
    } else {
      c.wait = 0;
      c.dx_dt = std::abs(rate * dt) >= std::abs(left) ? left / dt : rate;
    }
    set_turgor(s, d, c);
  }
}

void advance_dryness(State& s, double x_to, double dt) {
  for (Cell& c : s.cells) {
    if (c.dx_dt == 0) continue;
    const double x = c.x_over_x0 + c.dx_dt * dt;
    // The last step lands on x_to exactly (its rate was left / dt; within
    // round-off of it counts as there, or a last ulp could be chased forever).
    const bool there = (c.dx_dt < 0 ? x <= x_to : x >= x_to) || std::abs(x - x_to) <= 1e-12;
    c.x_over_x0 = there ? x_to : x;
  }
}

bool dryness_reached(const State& s, double x_to) {
  for (const Cell& c : s.cells)
    if (c.x_over_x0 != x_to) return false;
  return true;
}

std::pair<int, double> longest_wait(const State& s) {
  std::pair<int, double> w{-1, 0.0};
  for (size_t k = 0; k < s.cells.size(); ++k)
    if (s.cells[k].wait > w.second) w = {static_cast<int>(k), s.cells[k].wait};
  return w;
}

void record_fresh_reference(State& s) {
  for (Cell& c : s.cells) {
    c.L_turgid.resize(c.wall_count);
    for (int e = 0; e < c.wall_count; ++e)
      c.L_turgid[e] = (s.p.x.col(c.wall(e + 1)) - s.p.x.col(c.wall(e))).norm();
    c.fluid_mass_fresh.resize(c.fluid_count);
    for (int q = 0; q < c.fluid_count; ++q) c.fluid_mass_fresh[q] = s.p.mass[c.fluid_begin + q];
    c.wall_mass_fresh = s.p.mass[c.wall_begin];
  }
}

}  // namespace drycell
