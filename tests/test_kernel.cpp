// The quartic smoothing kernel (Liu, Liu & Lam 2003, model/kernel.hpp):
// normalisation, support, derivative, and its moments on the square lattice
// the fluid is set up on. The Wendland C2 option (D34): the same, and the
// property it is there for (a Fourier transform that is nowhere negative).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include <Eigen/Core>

#include "helpers.hpp"
#include "model/kernel.hpp"

namespace drycell {
namespace {

constexpr double kPi = std::numbers::pi;

// Gauss-Legendre, 8 points on [-1, 1].
constexpr double kGx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr double kGw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

template <class F>
double integrate(F f, double a, double b, int panels) {
  double sum = 0;
  const double w = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * w, half = 0.5 * w;
    for (int k = 0; k < 4; ++k) sum += kGw[k] * half * (f(mid + half * kGx[k]) + f(mid - half * kGx[k]));
  }
  return sum;
}

TEST(Kernel, RadialIntegralIsOne) {
  // W r is a polynomial of degree 5 on [0, 2h]: 8-point Gauss-Legendre is exact,
  // so only round-off (~1e-15) separates the integral from 1.
  for (double h : {1e-6, 5.6e-6, 1.0}) {
    const double I = integrate([&](double r) { return 2 * kPi * r * kernel::W(r, h); }, 0.0, 2 * h, 4);
    EXPECT_NEAR(I, 1.0, 1e-13) << "h = " << h;
  }
}

TEST(Kernel, PlaneQuadratureIsOne) {
  // Midpoint rule on a Cartesian grid of spacing h/200 over [-2h, 2h]^2. W is
  // C^1 across r = 2h (W'' jumps), so the rule's error falls off like
  // (dx/h)^3.5 ~ 1e-8; 1e-6 is the brief's quadrature tolerance.
  const double h = 3.7e-6, dx = h / 200;
  const int n = 800;
  double sum = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = -2 * h + (i + 0.5) * dx, y = -2 * h + (j + 0.5) * dx;
      sum += kernel::W(std::hypot(x, y), h);
    }
  EXPECT_NEAR(sum * dx * dx, 1.0, 1e-6);
}

TEST(Kernel, CompactSupportAndCutoff) {
  const double h = 2.0e-6, a = 15.0 / (7.0 * kPi * h * h);
  EXPECT_EQ(kernel::W(2 * h, h), 0.0);
  EXPECT_EQ(kernel::W(3 * h, h), 0.0);
  EXPECT_EQ(kernel::dWdr(2 * h, h), 0.0);
  EXPECT_EQ(kernel::dWdr(2.5 * h, h), 0.0);
  EXPECT_EQ(kernel::dWdr_over_r(2.5 * h, h), 0.0);
  EXPECT_DOUBLE_EQ(kernel::W(0, h), a * 2.0 / 3.0);
  EXPECT_EQ(kernel::dWdr(0, h), 0.0);
  // The quartic factors as a (R-2)^2 (1/6 + R/6 - 5 R^2/32): W and dW/dr vanish
  // at R = 2 but W'' does not (-a/4 h^2), so W is C^1 at the cut-off and, as
  // printed by Liu, Liu & Lam, slightly negative for R* < R < 2 with
  // R* = (16 + sqrt(1216))/30 = 1.6957; the minimum, at R = 1.8, is
  // -19 a/12000 = -0.2375 % of W(0).
  const double Rstar = (16.0 + std::sqrt(1216.0)) / 30.0;
  double wmin = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double R = k * 1e-3;
    const double w = kernel::W(R * h, h);
    EXPECT_NEAR(w, a * (R - 2) * (R - 2) * (1.0 / 6 + R / 6 - 5.0 * R * R / 32), 1e-14 * a) << "R = " << R;
    if (R < Rstar - 1e-9) {
      EXPECT_GT(w, 0.0) << "R = " << R;
    }
    if (R > Rstar + 1e-9 && R < 2.0) {
      EXPECT_LT(w, 0.0) << "R = " << R;
    }
    if (k > 0 && R <= Rstar) {  // decreasing from the centre up to the zero crossing
      EXPECT_LT(w, kernel::W((R - 1e-3) * h, h)) << "R = " << R;
    }
    wmin = std::min(wmin, w);
  }
  EXPECT_NEAR(wmin, -19 * a / 12000, 1e-12 * a);
  EXPECT_NEAR(kernel::W(1.8 * h, h), -19 * a / 12000, 1e-14 * a);
  // Just inside the support, W ~ -(a/8)(2-R)^2 and dW/dr ~ (a/4h)(2-R); at
  // 2 - R = 1e-3 the next-order terms are 0.37 % and 0.55 % (1 % tolerance).
  const double e = 1e-3, inside = (2 - e) * h;
  EXPECT_NEAR(kernel::W(inside, h), -a / 8 * e * e, 1e-2 * a / 8 * e * e);
  EXPECT_NEAR(kernel::dWdr(inside, h), a / (4 * h) * e, 1e-2 * a / (4 * h) * e);
}

TEST(Kernel, DerivativeMatchesFiniteDifferences) {
  // Central difference with step d = 1e-5 h: truncation d^2 W'''/6 ~ 1e-10 of
  // |W'|max, round-off eps W / d ~ 1e-11 of it. 1e-8 leaves margin; a wrong
  // coefficient in dWdr is an O(1) error.
  const double h = 4.2e-6, d = 1e-5 * h;
  double gmax = 0;
  for (int k = 0; k <= 200; ++k) gmax = std::max(gmax, std::abs(kernel::dWdr(k * 0.01 * h, h)));
  for (int k = 1; k < 200; ++k) {
    const double r = k * 0.01 * h;
    const double fd = (kernel::W(r + d, h) - kernel::W(r - d, h)) / (2 * d);
    EXPECT_NEAR(kernel::dWdr(r, h), fd, 1e-8 * gmax) << "R = " << r / h;
    EXPECT_NEAR(kernel::dWdr_over_r(r, h) * r, kernel::dWdr(r, h), 1e-13 * gmax) << "R = " << r / h;
  }
}

// 2-D Fourier transform of the radial kernel, W^(kappa) = 2 pi int W(r) J0(kappa r) r dr.
double kernel_ft(double kappa, double h) {
  return integrate([&](double r) { return 2 * kPi * r * kernel::W(r, h) * std::cyl_bessel_j(0.0, kappa * r); }, 0.0,
                   2 * h, 400);
}

// Poisson summation: sum_j x0^2 W(x_j) = sum_k W^(2 pi k / x0) over the
// reciprocal lattice; the k = 0 term is the integral (1). Sum of the others
// with |k| <= K (in units of 2 pi / x0).
double poisson_error(double h, double x0, int K) {
  std::map<int, int> shells;  // |k|^2 -> multiplicity
  for (int a = -K; a <= K; ++a)
    for (int b = -K; b <= K; ++b)
      if ((a || b) && a * a + b * b <= K * K) ++shells[a * a + b * b];
  double s = 0;
  for (auto [k2, mult] : shells) s += mult * kernel_ft(2 * kPi / x0 * std::sqrt(static_cast<double>(k2)), h);
  return s;
}

TEST(Kernel, LatticeMomentsAtInteriorPoint) {
  // Square lattice of spacing x0 with h = 1.2 x0 (the fluid set-up), a
  // particle at the origin with its full support (2h = 2.4 x0) on the lattice.
  const double x0 = 4.6875e-6, h = 1.2 * x0, V = x0 * x0;
  double sum = 0, gabs = 0;
  Eigen::Vector2d grad = Eigen::Vector2d::Zero();
  for (int j = -4; j <= 4; ++j)
    for (int i = -4; i <= 4; ++i) {
      const Eigen::Vector2d xi(0, 0), xj(i * x0, j * x0);
      const Eigen::Vector2d dx = xi - xj;
      const double r = dx.norm();
      sum += V * kernel::W(r, h);
      const Eigen::Vector2d g = kernel::dWdr_over_r(r, h) * dx;
      grad += V * g;
      gabs += V * g.norm();
    }
  const double err = sum - 1.0;
  // The lattice sum is not the integral: by Poisson summation the error is the
  // sum of the kernel's Fourier transform over the non-zero reciprocal lattice
  // vectors. Terms decay like |k|^-3.5 (W'' jumps at 2h), so the part beyond
  // |k| = 16 is smaller than the change from |k| <= 8 to |k| <= 16: that change
  // is the tolerance (~9e-6 here).
  const double p8 = poisson_error(h, x0, 8), p16 = poisson_error(h, x0, 16);
  RecordProperty("lattice_sum_error", test::sci(err));
  EXPECT_NEAR(err, p16, std::abs(p16 - p8)) << "Poisson prediction " << p16 << " (|k|<=8: " << p8 << ")";
  // Known size at h/x0 = 1.2: +0.83 %, inside the 1e-2 a quartic kernel on a
  // lattice at this h/x0 is expected to miss by.
  EXPECT_GT(err, 0.0);
  EXPECT_LT(std::abs(err), 1e-2);
  // By the lattice's point symmetry the gradient terms cancel pair by pair:
  // x_i - x_j of opposite neighbours are exact negatives, so only the order of
  // the 80 additions leaves round-off, a few eps of sum |grad W| V.
  EXPECT_LT(grad.norm(), 1e-14 * gabs) << "sum grad W V = " << grad.transpose();
}

// sum_j x0^2 W(x_j) - 1 on a square lattice at h = f x0, the point on a site.
double lattice_sum_error(kernel::Kind kind, double f) {
  const double x0 = 1e-5;
  double sum = 0;
  for (int j = -5; j <= 5; ++j)
    for (int i = -5; i <= 5; ++i) sum += x0 * x0 * kernel::W(std::hypot(i * x0, j * x0), f * x0, kind);
  return sum - 1.0;
}

TEST(Kernel, LatticeSumErrorFallsWithSmoothingLength) {
  // The discretisation error of the lattice sum shrinks as more neighbours
  // enter the support: h/x0 = 1.0, 1.2, 1.5, 2.0.
  double prev = 1e9;
  for (double f : {1.0, 1.2, 1.5, 2.0}) {
    const double err = std::abs(lattice_sum_error(kernel::Kind::Quartic, f));
    EXPECT_LT(err, prev) << "h/x0 = " << f;
    prev = err;
  }
}

// Wendland C2 (D34). W r is a polynomial of degree 6 on [0, 2h]: 8-point
// Gauss-Legendre is exact.
TEST(WendlandKernel, RadialIntegralIsOneAndSupportIs2h) {
  for (double h : {1e-6, 5.6e-6, 1.0}) {
    const double I = integrate([&](double r) { return 2 * kPi * r * kernel::W_wendland(r, h); }, 0.0, 2 * h, 4);
    EXPECT_NEAR(I, 1.0, 1e-13) << "h = " << h;
    EXPECT_EQ(kernel::W_wendland(2 * h, h), 0.0);
    EXPECT_EQ(kernel::dWdr_over_r_wendland(2.5 * h, h), 0.0);
    EXPECT_DOUBLE_EQ(kernel::W_wendland(0, h), 7.0 / (4 * kPi * h * h));
  }
  EXPECT_EQ(kernel::W(0.3, 1.0, kernel::Kind::WendlandC2), kernel::W_wendland(0.3, 1.0));
  EXPECT_EQ(kernel::W(0.3, 1.0, kernel::Kind::Quartic), kernel::W(0.3, 1.0));
}

TEST(WendlandKernel, GradientIsTheDerivativeAndThePairTableFormAgrees) {
  const double h = 2.0;
  const kernel::GradOverRWendland grad(h);
  for (int k = 1; k < 200; ++k) {
    const double r = k * 0.01 * h, d = 1e-6 * h;
    const double fd = (kernel::W_wendland(r + d, h) - kernel::W_wendland(r - d, h)) / (2 * d);
    EXPECT_NEAR(kernel::dWdr_over_r_wendland(r, h) * r, fd, 1e-8 * std::abs(fd) + 1e-12) << "R = " << r / h;
    EXPECT_NEAR(grad(r), kernel::dWdr_over_r_wendland(r, h), 1e-14 * std::abs(grad(r))) << "R = " << r / h;
    EXPECT_LT(grad(r), 0.0) << "W falls monotonically: R = " << r / h;
  }
}

// 2-D Fourier transform of either kernel at h = 1.
double ft(double kappa, kernel::Kind kind) {
  return integrate([&](double r) { return 2 * kPi * r * kernel::W(r, 1.0, kind) * std::cyl_bessel_j(0.0, kappa * r); },
                   0.0, 2.0, 100);
}

// Why the option exists (Dehnen & Aly 2012): a kernel whose Fourier transform
// goes negative lets particles pair at large h/spacing; Wendland C2's is
// positive at every wave number. Scanned over kappa h in (0, 40]; the
// quartic's most negative value and where it lies are recorded.
TEST(WendlandKernel, FourierTransformIsNowhereNegativeUnlikeTheQuartic) {
  double wmin = 1e9, qmin = 1e9, qat = 0;
  for (int k = 1; k <= 400; ++k) {
    const double kappa = 0.1 * k;
    wmin = std::min(wmin, ft(kappa, kernel::Kind::WendlandC2));
    const double q = ft(kappa, kernel::Kind::Quartic);
    if (q < qmin) qmin = q, qat = kappa;
  }
  RecordProperty("quartic_ft_min", test::sci(qmin));
  RecordProperty("quartic_ft_min_at_kappa_h", test::sci(qat));
  RecordProperty("wendland_ft_min", test::sci(wmin));
  EXPECT_GT(wmin, -1e-9);
  EXPECT_LT(qmin, -1e-4) << "the quartic's transform is negative somewhere (at kappa h = " << qat << ")";
}

TEST(WendlandKernel, LatticeSumIsWithinTwoPercentAtTheSetUpSmoothingLength) {
  // The price of the option: a larger density bias on the set-up lattice
  // (h/x0 = 1.2) than the quartic's +0.83 %, and falling with h/x0.
  double prev = 1e9;
  for (double f : {1.0, 1.2, 1.5, 2.0}) {
    const double err = lattice_sum_error(kernel::Kind::WendlandC2, f);
    if (f == 1.2) {
      RecordProperty("lattice_sum_error_1.2", test::sci(err));
      EXPECT_GT(err, 0.01);
      EXPECT_LT(err, 0.02);
    }
    EXPECT_LT(std::abs(err), prev) << "h/x0 = " << f;
    prev = std::abs(err);
  }
}

}  // namespace
}  // namespace drycell
