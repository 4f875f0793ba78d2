#pragma once
// The statistics a study report needs, written here (no statistics library):
// the regularised incomplete beta function, Student's t distribution, the
// ensemble mean with its confidence half-width, and Welch's two-sample t-test
// with Cohen's d.
#include <vector>

namespace drycell::study {

// I_x(a, b), a, b > 0, 0 <= x <= 1 (continued fraction, modified Lentz).
double incomplete_beta(double x, double a, double b);
// P(T <= t) for Student's t with df > 0 degrees of freedom (df need not be an integer).
double student_t_cdf(double t, double df);
// The t with P(T <= t) = p, 0 < p < 1 (bisection on the CDF to 1e-12).
double student_t_quantile(double p, double df);

struct Summary {
  int n = 0;
  double mean = 0, sd = 0;  // sd: sample standard deviation (n - 1), 0 when n < 2
  double half_width = 0;    // of the two-sided confidence interval; NaN when n < 2
};
// NaN values are left out.
Summary summarise(const std::vector<double>& v, double confidence = 0.95);

struct Welch {
  double diff = 0;  // mean(b) - mean(a)
  double t = 0, df = 0, p = 0;  // two-sided p
  double cohen_d = 0;           // diff / pooled standard deviation
  int na = 0, nb = 0;
  bool valid = false;           // false: no variance at all, or a group is empty
};
// Welch's unequal-variance t-test of b against a. A group of one value is
// taken as exact (variance 0): the comparison becomes a one-sample test of
// the other group against it (a study's dense tissue has one layout).
Welch welch_test(const std::vector<double>& a, const std::vector<double>& b);

// PASS: p < alpha and diff has the expected sign; FAIL: p < alpha and the
// other sign; INCONCLUSIVE otherwise (p >= alpha, or the test is not valid).
const char* verdict(const Welch& w, int expected_sign, double alpha = 0.05);

}  // namespace drycell::study
