#pragma once
// The SPH smoothing kernels, 2-D, support 2h (decision D34).
// Quartic of Liu, Liu & Lam (2003), the paper's:
//   W(R,h) = 15/(7 pi h^2) (2/3 - 9/8 R^2 + 19/24 R^3 - 5/32 R^4), R = r/h <= 2.
// Wendland C2 (Wendland 1995; Dehnen & Aly 2012), an option:
//   W(R,h) = 7/(4 pi h^2) (1 - R/2)^4 (2R + 1), R <= 2.
// Why the option: the quartic's Fourier transform dips below zero (kappa h
// near 8.4), Wendland C2's does not, so its particles cannot pair (Dehnen &
// Aly 2012), at a density bias of +1.8 % on the lattice at h/spacing 1.2.
// Measured: the dried cells' fluid clumps with it too, so that pairing is
// not what clumps them (docs/consistency.md); the option stays for study.
#include <numbers>

namespace drycell::kernel {

enum class Kind { Quartic, WendlandC2 };

inline double norm2d(double h) { return 15.0 / (7.0 * std::numbers::pi * h * h); }
inline double norm2d_wendland(double h) { return 7.0 / (4.0 * std::numbers::pi * h * h); }

inline double W(double r, double h) {
  const double R = r / h;
  if (R >= 2.0) return 0.0;
  const double R2 = R * R;
  return norm2d(h) * (2.0 / 3.0 - 9.0 / 8.0 * R2 + 19.0 / 24.0 * R2 * R - 5.0 / 32.0 * R2 * R2);
}

inline double W_wendland(double r, double h) {
  const double R = r / h;
  if (R >= 2.0) return 0.0;
  const double u = 1.0 - 0.5 * R, u2 = u * u;
  return norm2d_wendland(h) * u2 * u2 * (2.0 * R + 1.0);
}

inline double W(double r, double h, Kind k) { return k == Kind::Quartic ? W(r, h) : W_wendland(r, h); }

// dW/dr (scalar); the gradient with respect to x_i is dWdr * (x_i - x_j) / r.
inline double dWdr(double r, double h) {
  const double R = r / h;
  if (R >= 2.0) return 0.0;
  return norm2d(h) / h * (-9.0 / 4.0 * R + 19.0 / 8.0 * R * R - 5.0 / 8.0 * R * R * R);
}

// (1/r) dW/dr, finite at r -> 0 (used for gradients and viscosity).
inline double dWdr_over_r(double r, double h) {
  const double R = r / h;
  if (R >= 2.0) return 0.0;
  return norm2d(h) / (h * h) * (-9.0 / 4.0 + 19.0 / 8.0 * R - 5.0 / 8.0 * R * R);
}

// Wendland C2: dW/dR = -5 R (1 - R/2)^3 norm, so (1/r) dW/dr = -5 (1 - R/2)^3 norm / h^2.
inline double dWdr_over_r_wendland(double r, double h) {
  const double R = r / h;
  if (R >= 2.0) return 0.0;
  const double u = 1.0 - 0.5 * R;
  return -5.0 * norm2d_wendland(h) / (h * h) * u * u * u;
}

// The same (1/r) dW/dr with the h-dependent factors taken out of the pair
// loop (no division per pair); valid for r < 2h, the caller tests the range.
struct GradOverR {
  double inv_h, c;
  explicit GradOverR(double h) : inv_h(1.0 / h), c(norm2d(h) / (h * h)) {}
  double operator()(double r) const {
    const double R = r * inv_h;
    return c * (-9.0 / 4.0 + R * (19.0 / 8.0 - 5.0 / 8.0 * R));
  }
};

struct GradOverRWendland {
  double inv_h, c;
  explicit GradOverRWendland(double h) : inv_h(1.0 / h), c(-5.0 * norm2d_wendland(h) / (h * h)) {}
  double operator()(double r) const {
    const double u = 1.0 - 0.5 * r * inv_h;
    return c * u * u * u;
  }
};

}  // namespace drycell::kernel
