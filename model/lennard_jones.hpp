#pragma once
// The paper's Lennard-Jones type contact (eq. A.6): force on a from b is
// f(r) x_ab with f(r) = f0 [(r0/r)^8 - (r0/r)^4] / r^2. Repulsive for r < r0,
// attractive for r > r0 (the attraction branch is used up to a cut-off).
#include <cmath>

namespace drycell::lj {

inline double f_over_r(double r2, double f0, double r0) {
  const double q2 = r0 * r0 / r2;
  const double q4 = q2 * q2;
  return f0 * (q4 * q4 - q4) / r2;
}

// Potential with -dE/dr = f(r) r; E(r0) = 0 (used by the force/energy test).
inline double energy(double r, double f0, double r0) {
  const double q = r0 / r;
  return f0 * (std::pow(q, 8) / 8.0 - std::pow(q, 4) / 4.0 + 1.0 / 8.0);
}

}  // namespace drycell::lj
