// The study report's statistics (validation/study/stats.hpp) against values
// known in closed form or from printed t tables.
#include <gtest/gtest.h>

#include <cmath>

#include "validation/study/stats.hpp"

namespace drycell::study {
namespace {

TEST(StudyStats, IncompleteBetaClosedForms) {
  // I_x(1, 1) = x; I_x(2, 2) = 3x^2 - 2x^3; I_0.5(2, 3) = 11/16 (binomial sum).
  EXPECT_NEAR(incomplete_beta(0.37, 1, 1), 0.37, 1e-14);
  EXPECT_NEAR(incomplete_beta(0.3, 2, 2), 3 * 0.09 - 2 * 0.027, 1e-14);
  EXPECT_NEAR(incomplete_beta(0.5, 2, 3), 11.0 / 16.0, 1e-14);
  // I_x(a, 1) = x^a; symmetry I_x(a, b) = 1 - I_{1-x}(b, a), on both sides of the switch point.
  EXPECT_NEAR(incomplete_beta(0.8, 3.5, 1), std::pow(0.8, 3.5), 1e-13);
  for (double x : {0.05, 0.4, 0.6, 0.95})
    EXPECT_NEAR(incomplete_beta(x, 2.5, 7.0), 1.0 - incomplete_beta(1 - x, 7.0, 2.5), 1e-13);
  EXPECT_EQ(incomplete_beta(0, 2, 3), 0.0);
  EXPECT_EQ(incomplete_beta(1, 2, 3), 1.0);
  EXPECT_TRUE(std::isnan(incomplete_beta(1.5, 2, 3)));
}

TEST(StudyStats, StudentTCdfClosedForms) {
  // df = 1 is Cauchy: F(t) = 1/2 + atan(t)/pi; df = 2: F(t) = 1/2 + t / (2 sqrt(2 + t^2)).
  for (double t : {-3.0, -1.0, 0.0, 0.5, 1.0, 7.0}) {
    EXPECT_NEAR(student_t_cdf(t, 1), 0.5 + std::atan(t) / M_PI, 1e-13) << t;
    EXPECT_NEAR(student_t_cdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-13) << t;
  }
  // Very many degrees of freedom: the normal distribution.
  EXPECT_NEAR(student_t_cdf(1.959963985, 1e7), 0.975, 1e-6);
}

TEST(StudyStats, StudentTQuantilesMatchTables) {
  // Two-sided 95 % critical values, t_{0.975, df}, as printed in t tables.
  const double df[] = {1, 2, 5, 10, 30};
  const double t[] = {12.7062, 4.3027, 2.5706, 2.2281, 2.0423};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(student_t_quantile(0.975, df[k]), t[k], 1e-4) << df[k];
  EXPECT_NEAR(student_t_quantile(0.5, 4), 0.0, 1e-10);
  EXPECT_NEAR(student_t_quantile(0.025, 10), -2.2281, 1e-4);
}

TEST(StudyStats, SummaryConfidenceHalfWidth) {
  const Summary s = summarise({1, 2, 3, NAN});
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.mean, 2);
  EXPECT_DOUBLE_EQ(s.sd, 1);
  EXPECT_NEAR(s.half_width, 4.3027 / std::sqrt(3.0), 1e-4);
  EXPECT_TRUE(std::isnan(summarise({5}).half_width));
}

TEST(StudyStats, WelchByHand) {
  // a: mean 2.5, var 5/3; b: mean 5, var 2.5. se^2 = 5/12 + 1/2 = 11/12.
  const Welch w = welch_test({1, 2, 3, 4}, {3, 4, 5, 6, 7});
  ASSERT_TRUE(w.valid);
  EXPECT_NEAR(w.diff, 2.5, 1e-14);
  EXPECT_NEAR(w.t, 2.5 / std::sqrt(11.0 / 12.0), 1e-12);
  const double df = (11.0 / 12) * (11.0 / 12) / ((5.0 / 12) * (5.0 / 12) / 3 + 0.25 / 4);
  EXPECT_NEAR(w.df, df, 1e-12);
  EXPECT_NEAR(w.p, 2 * student_t_cdf(-w.t, df), 1e-15);
  EXPECT_GT(w.p, 0.02);  // t tables, df 7: t = 2.998 at p 0.02 and 2.365 at p 0.05
  EXPECT_LT(w.p, 0.05);
  EXPECT_NEAR(w.cohen_d, 2.5 / std::sqrt((3 * 5.0 / 3 + 4 * 2.5) / 7), 1e-12);
}

TEST(StudyStats, ExactGroupIsAOneSampleTest) {
  // Against the exact value 1: mean 0.92, sd 0.02, t = -0.08 / (0.02 / sqrt 3), df = 2.
  const Welch w = welch_test({1.0}, {0.90, 0.92, 0.94});
  ASSERT_TRUE(w.valid);
  const double t = -0.08 / (0.02 / std::sqrt(3.0));
  EXPECT_NEAR(w.t, t, 1e-9);
  EXPECT_NEAR(w.df, 2, 1e-12);
  EXPECT_NEAR(w.p, 2 * (0.5 + t / (2 * std::sqrt(2 + t * t))), 1e-9);
}

TEST(StudyStats, VerdictsPassFailInconclusive) {
  const Welch clear = welch_test({1.0, 1.1, 0.9, 1.05}, {2.0, 2.1, 1.9, 2.05});
  EXPECT_STREQ(verdict(clear, +1), "PASS");
  EXPECT_STREQ(verdict(clear, -1), "FAIL");
  const Welch noisy = welch_test({1.0, 2.0, 0.5, 1.5}, {1.2, 2.1, 0.4, 1.6});
  EXPECT_GE(noisy.p, 0.05);
  EXPECT_STREQ(verdict(noisy, +1), "INCONCLUSIVE");
  EXPECT_STREQ(verdict(noisy, -1), "INCONCLUSIVE");
  // No variance at all (two single values): nothing can be said.
  const Welch none = welch_test({1.0}, {2.0});
  EXPECT_FALSE(none.valid);
  EXPECT_STREQ(verdict(none, +1), "INCONCLUSIVE");
}

}  // namespace
}  // namespace drycell::study
