// Shape metrics (docs/model-decisions.md D28, model/measure.cpp) on polygons whose
// answers are known, plus the point-in-polygon and distance helpers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/measure.hpp"

namespace drycell {
namespace {

constexpr double kPi = std::numbers::pi;
using Poly = std::vector<Eigen::Vector2d>;

Poly ellipse(double a, double b, int n, double angle = 0, Eigen::Vector2d c = Eigen::Vector2d::Zero()) {
  Poly p;
  const double ca = std::cos(angle), sa = std::sin(angle);
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * k / n, x = a * std::cos(t), y = b * std::sin(t);
    p.emplace_back(c.x() + ca * x - sa * y, c.y() + sa * x + ca * y);
  }
  return p;
}

TEST(Metrics, Circle) {
  // Regular n-gon inscribed in radius r: A = n r^2 sin(2pi/n)/2 and
  // P = 2 n r sin(pi/n) exactly (to round-off); the continuum circle differs by
  // a relative (2pi/n)^2/6 = 3.9e-7 in A (and D, R, C, major by at most that)
  // and (pi/n)^2/6 = 1e-7 in P. Tolerances 5e-7 and 2e-7.
  const double r = 80e-6;
  const int n = 4096;
  const Shape s = polygon_shape(ellipse(r, r, n, 0, {3e-4, -1e-4}));
  EXPECT_NEAR(s.A, 0.5 * n * r * r * std::sin(2 * kPi / n), 1e-12 * s.A);
  EXPECT_NEAR(s.P, 2.0 * n * r * std::sin(kPi / n), 1e-12 * s.P);
  EXPECT_NEAR(s.A / (kPi * r * r), 1.0, 5e-7);
  EXPECT_NEAR(s.P / (2 * kPi * r), 1.0, 2e-7);
  EXPECT_NEAR(s.D, 2 * r, 5e-7 * 2 * r);
  EXPECT_NEAR(s.R, 1.0, 5e-7);
  // An n-gon (n >= 3) has an isotropic second moment: EL = 1 to round-off.
  EXPECT_NEAR(s.EL, 1.0, 1e-9);
  EXPECT_NEAR(s.major, 2 * r, 5e-7 * 2 * r);
  EXPECT_NEAR(s.C, 1.0, 5e-7);
  EXPECT_NEAR(s.centroid.x(), 3e-4, 1e-12);
  EXPECT_NEAR(s.centroid.y(), -1e-4, 1e-12);
}

TEST(Metrics, EllipseAxesElongationCompactness) {
  // The ellipse polygon is the affine image of the regular n-gon, so its area
  // and second moments carry the same relative (2pi/n)^2 ~ 2.4e-6 error; the
  // axes (square roots) half of it. Tolerances 3e-6.
  const double a = 90e-6, b = 50e-6;
  const int n = 4096;
  const Shape s = polygon_shape(ellipse(a, b, n));
  EXPECT_NEAR(s.A / (kPi * a * b), 1.0, 3e-6);
  EXPECT_NEAR(s.major / (2 * a), 1.0, 3e-6);
  EXPECT_NEAR(s.minor / (2 * b), 1.0, 3e-6);
  // EL and C come out exact for the affine n-gon: both moments shrink alike.
  EXPECT_NEAR(s.EL, a / b, 1e-9);
  EXPECT_NEAR(s.C, std::sqrt(a * b) / a, 3e-6);
  // Ramanujan's perimeter (relative error ~ h^5 / 2^16 with h = ((a-b)/(a+b))^2)
  // against the polygon's (lower by ~ (pi/n)^2/6 ~ 1e-7).
  const double h = std::pow((a - b) / (a + b), 2);
  const double P = kPi * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
  EXPECT_NEAR(s.P / P, 1.0, 1e-6);
  EXPECT_LT(s.R, 1.0);
}

TEST(Metrics, EllipseOrientationAndPositionIndependence) {
  const double a = 90e-6, b = 50e-6;
  const Shape ref = polygon_shape(ellipse(a, b, 2048));
  for (double angle : {0.3, 1.0, kPi / 2, 2.5}) {
    const Shape s = polygon_shape(ellipse(a, b, 2048, angle, {1e-3, 2e-3}));
    // Rotation and translation change only round-off: the centroid is
    // subtracted before the moments, relative 1e-9 is ~1e5 eps.
    EXPECT_NEAR(s.A, ref.A, 1e-9 * ref.A) << "angle " << angle;
    EXPECT_NEAR(s.P, ref.P, 1e-9 * ref.P) << "angle " << angle;
    EXPECT_NEAR(s.major, ref.major, 1e-9 * ref.major) << "angle " << angle;
    EXPECT_NEAR(s.minor, ref.minor, 1e-9 * ref.minor) << "angle " << angle;
    EXPECT_NEAR(s.EL, ref.EL, 1e-9 * ref.EL) << "angle " << angle;
    EXPECT_NEAR(s.C, ref.C, 1e-9) << "angle " << angle;
    EXPECT_NEAR(s.R, ref.R, 1e-9) << "angle " << angle;
  }
}

TEST(Metrics, ClockwiseEqualsCounterClockwise) {
  Poly p = ellipse(70e-6, 40e-6, 512, 0.4);
  const Shape ccw = polygon_shape(p);
  std::reverse(p.begin(), p.end());
  const Shape cw = polygon_shape(p);
  EXPECT_NEAR(cw.A, ccw.A, 1e-12 * ccw.A);
  EXPECT_NEAR(cw.major, ccw.major, 1e-12 * ccw.major);
  EXPECT_NEAR(cw.minor, ccw.minor, 1e-12 * ccw.minor);
  EXPECT_NEAR(cw.centroid.x(), ccw.centroid.x(), 1e-15);
}

TEST(Metrics, Square) {
  // Square of side s: R = pi/4; <x^2> = <y^2> = s^2/12, so the equivalent
  // ellipse has major = minor = 4 sqrt(s^2/12); C = sqrt(4/pi) s / major
  // = sqrt(3/pi). The polygon formulas are exact: round-off tolerances.
  const double side = 60e-6;
  for (int per_side : {1, 10}) {  // corners only, and with collinear points on the edges
    Poly p;
    const Eigen::Vector2d c[4] = {{0, 0}, {side, 0}, {side, side}, {0, side}};
    for (int e = 0; e < 4; ++e)
      for (int t = 0; t < per_side; ++t) p.push_back(c[e] + (c[(e + 1) % 4] - c[e]) * (double(t) / per_side));
    const Shape s = polygon_shape(p);
    EXPECT_NEAR(s.A, side * side, 1e-12 * side * side);
    EXPECT_NEAR(s.P, 4 * side, 1e-12 * side);
    EXPECT_NEAR(s.R, kPi / 4, 1e-12);
    EXPECT_NEAR(s.major, 4 * std::sqrt(side * side / 12), 1e-12 * side);
    EXPECT_NEAR(s.minor, 4 * std::sqrt(side * side / 12), 1e-12 * side);
    EXPECT_NEAR(s.EL, 1.0, 1e-12);
    EXPECT_NEAR(s.C, std::sqrt(3 / kPi), 1e-12);
    EXPECT_NEAR(s.centroid.x(), side / 2, 1e-15);
    EXPECT_NEAR(s.centroid.y(), side / 2, 1e-15);
  }
}

TEST(Metrics, Rectangle) {
  // Rectangle w x t: <x^2> = w^2/12, so major = 4 w / sqrt(12), EL = w/t.
  const double w = 90e-6, t = 30e-6;
  const Poly p = {{0, 0}, {w, 0}, {w, t}, {0, t}};
  const Shape s = polygon_shape(p);
  EXPECT_NEAR(s.major, 4 * w / std::sqrt(12.0), 1e-12 * w);
  EXPECT_NEAR(s.minor, 4 * t / std::sqrt(12.0), 1e-12 * w);
  EXPECT_NEAR(s.EL, w / t, 1e-12);
  EXPECT_NEAR(s.R, 4 * kPi * w * t / std::pow(2 * (w + t), 2), 1e-12);
}

TEST(Metrics, WrinkledPolygon) {
  // r(t) = r0 (1 + eps cos(n t)), n = 8 wrinkles. Continuum: A = pi r0^2 (1 +
  // eps^2/2); P = int sqrt(r^2 + r'^2) dt by the periodic trapezoid rule on 2^16
  // points (spectrally accurate). The polygon on N = 8192 points differs from
  // the curve by ~ (kappa ds)^2 / 24 with curvature up to ~ (1 + eps n^2)/r0:
  // ~ 1e-6. Tolerance 1e-5.
  const double r0 = 70e-6, eps = 0.05;
  const int n = 8, N = 8192;
  Poly p;
  for (int k = 0; k < N; ++k) {
    const double t = 2 * kPi * k / N, r = r0 * (1 + eps * std::cos(n * t));
    p.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  const Shape s = polygon_shape(p);
  double P = 0;
  const int M = 1 << 16;
  for (int k = 0; k < M; ++k) {
    const double t = 2 * kPi * k / M, r = r0 * (1 + eps * std::cos(n * t)), dr = -r0 * eps * n * std::sin(n * t);
    P += std::sqrt(r * r + dr * dr) * 2 * kPi / M;
  }
  const double A = kPi * r0 * r0 * (1 + eps * eps / 2);
  EXPECT_NEAR(s.A / A, 1.0, 1e-5);
  EXPECT_NEAR(s.P / P, 1.0, 1e-5);
  EXPECT_NEAR(s.R, 4 * kPi * A / (P * P), 1e-5);
  // Wrinkles lengthen the outline far more than they add area: R well below 1
  // (here 0.93), while the 8-fold symmetry keeps the moment isotropic (EL = 1).
  EXPECT_LT(s.R, 0.95);
  EXPECT_NEAR(s.EL, 1.0, 1e-9);
}

TEST(Metrics, PointInPolygon) {
  const Poly sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(point_in_polygon({0.5, 0.5}, sq));
  EXPECT_TRUE(point_in_polygon({0.01, 0.99}, sq));
  EXPECT_FALSE(point_in_polygon({1.5, 0.5}, sq));
  EXPECT_FALSE(point_in_polygon({0.5, -0.01}, sq));
  EXPECT_FALSE(point_in_polygon({-3, 7}, sq));
  // Non-convex: an L shape; the notch is outside.
  const Poly L = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_TRUE(point_in_polygon({0.5, 1.5}, L));
  EXPECT_TRUE(point_in_polygon({1.5, 0.5}, L));
  EXPECT_FALSE(point_in_polygon({1.5, 1.5}, L));
  // Orientation does not matter.
  Poly Lr(L.rbegin(), L.rend());
  EXPECT_FALSE(point_in_polygon({1.5, 1.5}, Lr));
  EXPECT_TRUE(point_in_polygon({0.5, 1.5}, Lr));
}

TEST(Metrics, DistanceToPolygon) {
  const Poly sq = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_NEAR(distance_to_polygon({1, 1}, sq), 1.0, 1e-15);
  EXPECT_NEAR(distance_to_polygon({1, 0.25}, sq), 0.25, 1e-15);
  EXPECT_NEAR(distance_to_polygon({3, 1}, sq), 1.0, 1e-15);
  EXPECT_NEAR(distance_to_polygon({3, 3}, sq), std::sqrt(2.0), 1e-15);  // nearest is the corner
  EXPECT_NEAR(distance_to_polygon({2, 1}, sq), 0.0, 1e-15);
}

}  // namespace
}  // namespace drycell
