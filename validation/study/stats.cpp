#include "stats.hpp"

#include <cmath>
#include <limits>

namespace drycell::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of I_x(a, b) (valid for x < (a + 1) / (a + b + 2)),
// evaluated with the modified Lentz method.
double beta_fraction(double x, double a, double b) {
  const double tiny = 1e-300, eps = 1e-15;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= 1000; ++m) {
    // Even step: d_{2m} = m (b - m) x / ((a + 2m - 1)(a + 2m)).
    double num = m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
    d = 1.0 + num * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + num / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    f *= d * c;
    // Odd step: d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)).
    num = -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
    d = 1.0 + num * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + num / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    f *= delta;
    if (std::abs(delta - 1.0) < eps) break;
  }
  return f;
}

}  // namespace

double incomplete_beta(double x, double a, double b) {
  if (!(a > 0) || !(b > 0) || !(x >= 0) || !(x <= 1)) return kNaN;
  if (x == 0 || x == 1) return x;
  // x^a (1-x)^b / (a B(a, b)), in logs.
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(x, a, b) / a;
  // The symmetry I_x(a, b) = 1 - I_{1-x}(b, a) keeps the fraction convergent.
  return 1.0 - front * beta_fraction(1.0 - x, b, a) / b;
}

double student_t_cdf(double t, double df) {
  if (!(df > 0) || std::isnan(t)) return kNaN;
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  // P(|T| > |t|) = I_{df/(df+t^2)}(df/2, 1/2) = 1 - I_{t^2/(df+t^2)}(1/2, df/2);
  // near t = 0 the second form, whose argument does not round to 1.
  const double t2 = t * t;
  if (t2 < df) {
    const double inner = incomplete_beta(t2 / (df + t2), 0.5, 0.5 * df);  // P(|T| < |t|)
    return t > 0 ? 0.5 + 0.5 * inner : 0.5 - 0.5 * inner;
  }
  const double tail = incomplete_beta(df / (df + t2), 0.5 * df, 0.5);
  return t > 0 ? 1.0 - 0.5 * tail : 0.5 * tail;
}

double student_t_quantile(double p, double df) {
  if (!(p > 0 && p < 1) || !(df > 0)) return kNaN;
  double lo = -1.0, hi = 1.0;
  while (student_t_cdf(lo, df) > p) lo *= 2.0;
  while (student_t_cdf(hi, df) < p) hi *= 2.0;
  for (int k = 0; k < 200 && hi - lo > 1e-12 * std::max(1.0, std::abs(lo + hi)); ++k) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Summary summarise(const std::vector<double>& v, double confidence) {
  Summary s;
  double sum = 0;
  for (double x : v)
    if (!std::isnan(x)) sum += x, ++s.n;
  if (s.n == 0) {
    s.mean = s.sd = s.half_width = kNaN;
    return s;
  }
  s.mean = sum / s.n;
  double ss = 0;
  for (double x : v)
    if (!std::isnan(x)) ss += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;
  s.half_width = s.n > 1 ? student_t_quantile(0.5 + 0.5 * confidence, s.n - 1) * s.sd / std::sqrt(s.n) : kNaN;
  return s;
}

Welch welch_test(const std::vector<double>& a, const std::vector<double>& b) {
  const Summary sa = summarise(a, 0.95), sb = summarise(b, 0.95);
  Welch w;
  w.na = sa.n, w.nb = sb.n;
  if (sa.n == 0 || sb.n == 0) return w;
  w.diff = sb.mean - sa.mean;
  const double va = sa.sd * sa.sd / sa.n, vb = sb.sd * sb.sd / sb.n;  // 0 for a group of one
  const double se2 = va + vb;
  if (!(se2 > 0)) return w;
  double den = 0;
  if (va > 0) den += va * va / (sa.n - 1);
  if (vb > 0) den += vb * vb / (sb.n - 1);
  w.df = se2 * se2 / den;
  w.t = w.diff / std::sqrt(se2);
  w.p = 2.0 * student_t_cdf(-std::abs(w.t), w.df);
  const int dof = sa.n + sb.n - 2;
  const double pooled = dof > 0 ? std::sqrt(((sa.n - 1) * sa.sd * sa.sd + (sb.n - 1) * sb.sd * sb.sd) / dof) : 0.0;
  w.cohen_d = pooled > 0 ? w.diff / pooled : kNaN;
  w.valid = true;
  return w;
}

const char* verdict(const Welch& w, int expected_sign, double alpha) {
  if (!w.valid || !(w.p < alpha)) return "INCONCLUSIVE";
  return (w.diff > 0) == (expected_sign > 0) ? "PASS" : "FAIL";
}

}  // namespace drycell::study
