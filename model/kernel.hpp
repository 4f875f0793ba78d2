#pragma once
// Quartic smoothing kernel of Liu, Liu & Lam (2003), 2-D, support 2h:
// W(R,h) = 15/(7 pi h^2) (2/3 - 9/8 R^2 + 19/24 R^3 - 5/32 R^4), R = r/h <= 2.
#include <numbers>

namespace drycell::kernel {

inline double norm2d(double h) { return 15.0 / (7.0 * std::numbers::pi * h * h); }

inline double W(double r, double h) {
  const double R = r / h;
  if (R >= 2.0) return 0.0;
  const double R2 = R * R;
  return norm2d(h) * (2.0 / 3.0 - 9.0 / 8.0 * R2 + 19.0 / 24.0 * R2 * R - 5.0 / 32.0 * R2 * R2);
}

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

}  // namespace drycell::kernel
