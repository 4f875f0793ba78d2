#include "drying.hpp"

#include <algorithm>
#include <cmath>

namespace drycell {

double turgor_at(const Material& m, const DryingControl& d, double x) {
  return m.P_T * std::pow(x, d.turgor_exponent);
}

void apply_dryness(State& s, const DryingControl& d, double x_from, double x_to, double t) {
  const double frac = d.ramp_time > 0 ? std::clamp(t / d.ramp_time, 0.0, 1.0) : 1.0;
  const double x = x_from + (x_to - x_from) * frac;
  const double rate = (d.ramp_time > 0 && t < d.ramp_time) ? (x_to - x_from) / d.ramp_time : 0.0;
  const bool fresh = x >= 1.0;
  for (Cell& c : s.cells) {
    c.x_over_x0 = x;
    c.dx_dt = rate;
    c.P_T = turgor_at(s.mat, d, x);
    // Fresh: the material's osmotic potential. Dried, turgor-controlled:
    // osmosis settles where P = P_T(X). Prescribed moisture lists no osmosis;
    // Pi is kept at -P_T only so reports show one convention.
    c.Pi = fresh ? s.mat.Pi : -c.P_T;
  }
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
