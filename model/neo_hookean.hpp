#pragma once
// Neo-Hookean wall element (paper eqs. A.2, A.3, after Van Liedekerke 2010):
// tension F = G Z0 T0 (lambda - 1/(alpha^2 lambda^5)), lambda = L/L0,
// alpha = sqrt((beta + sqrt(beta^2 - 4 (beta - 1)/lambda^6)) / 2), beta = 0.5.
// alpha(lambda) lambda Z0 is also the cell height (eq. A.17).
#include <cmath>

namespace drycell::neo_hookean {

constexpr double kBeta = 0.5;

inline double alpha(double lambda) {
  const double l2 = lambda * lambda, l6 = l2 * l2 * l2;  // not std::pow: this runs per element per step
  return std::sqrt((kBeta + std::sqrt(kBeta * kBeta - 4.0 * (kBeta - 1.0) / l6)) / 2.0);
}

// Cell height over Z0 for a mean element extension lambda (eq. A.17), and its
// slope d(alpha lambda)/d lambda: 0 at lambda = 1, so the height coupling is
// second order about the set-up and grows as a wall contracts or stretches.
inline double height_ratio(double lambda) { return alpha(lambda) * lambda; }
inline double height_ratio_slope(double lambda) {
  // alpha^2 = (beta + s)/2 with s = sqrt(beta^2 - 4 (beta - 1)/lambda^6), so
  // d alpha^2/d lambda = 6 (beta - 1)/(lambda^7 s) and d alpha = that / (2 alpha).
  const double l2 = lambda * lambda, l6 = l2 * l2 * l2;
  const double s = std::sqrt(kBeta * kBeta - 4.0 * (kBeta - 1.0) / l6);
  const double a = std::sqrt((kBeta + s) / 2.0);
  const double dalpha = 3.0 * (kBeta - 1.0) / (l6 * lambda * s * a);  // (d alpha^2/d lambda)/(2 alpha)
  return a + lambda * dalpha;
}

// Tension divided by G Z0 T0 (dimensionless).
inline double tension(double lambda) {
  const double a = alpha(lambda);
  const double l2 = lambda * lambda;
  return lambda - 1.0 / (a * a * l2 * l2 * lambda);
}

// Energy of one element of rest length L0 stretched to lambda, divided by
// G Z0 T0: the integral of the tension over L from L0 to lambda L0
// (Gauss-Legendre, 8 points; used by tests of force = -dE/dx).
inline double energy_over_stiffness(double lambda, double L0) {
  static const double xg[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double wg[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const double mid = 0.5 * (lambda + 1.0), half = 0.5 * (lambda - 1.0);
  double sum = 0;
  for (int k = 0; k < 4; ++k)
    sum += wg[k] * (tension(mid + half * xg[k]) + tension(mid - half * xg[k]));
  return sum * half * L0;
}

// d tension / d lambda, for the wall-spring time step limit.
inline double stiffness(double lambda) {
  const double d = 1e-6 * lambda;
  return (tension(lambda + d) - tension(lambda - d)) / (2.0 * d);
}

}  // namespace drycell::neo_hookean
