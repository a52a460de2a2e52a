// The ensemble statistics against answers known in advance: Student t quantiles from the
// tables and from closed forms (1 and 2 degrees of freedom), mean / sd / t-interval of
// small data sets worked by hand, the least-squares slope interval on data with a known
// answer and its coverage on random data, Welch's interval, and the verdict of one
// interval (how those make a claim's verdict: test_study_verdict_rule.cpp).
#include "postproc/study/ensemble_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fdem::study;

TEST(StudyEnsembleStats, StudentTQuantilesMatchTheTables) {
  // Two-sided 95 % (p = 0.975), from standard tables (6+ digits).
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706205, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.302653, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 3), 3.182446, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.776445, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.262157, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 14), 2.144787, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.042272, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 1e7), 1.959964, 1e-5);  // → normal
  EXPECT_NEAR(student_t_quantile(0.95, 5), 2.015048, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.995, 10), 3.169273, 1e-6);
  // The three-digit values of the brief.
  EXPECT_NEAR(student_t_quantile(0.975, 3), 3.182, 5e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.262, 5e-4);
}

TEST(StudyEnsembleStats, StudentTClosedFormsAndSymmetry) {
  const double pi = std::acos(-1.0);
  for (double p : {0.6, 0.9, 0.975, 0.999}) {
    // 1 dof (Cauchy): tan(π(p − ½)); 2 dof: a·sqrt(2/(1 − a²)), a = 2p − 1.
    EXPECT_NEAR(student_t_quantile(p, 1), std::tan(pi * (p - 0.5)), 1e-8) << p;
    const double a = 2 * p - 1;
    EXPECT_NEAR(student_t_quantile(p, 2), a * std::sqrt(2 / (1 - a * a)), 1e-8) << p;
    EXPECT_NEAR(student_t_quantile(1 - p, 7), -student_t_quantile(p, 7), 1e-10) << p;
    EXPECT_NEAR(student_t_cdf(student_t_quantile(p, 3.5), 3.5), p, 1e-10) << p;
  }
  EXPECT_EQ(student_t_quantile(0.5, 4), 0.0);
  EXPECT_DOUBLE_EQ(student_t_cdf(0, 4), 0.5);
  EXPECT_NEAR(student_t_cdf(1, 1), 0.75, 1e-12);
  // Non-integer dof lie between their integer neighbours.
  const double t45 = student_t_quantile(0.975, 4.5);
  EXPECT_LT(t45, student_t_quantile(0.975, 4));
  EXPECT_GT(t45, student_t_quantile(0.975, 5));
  EXPECT_TRUE(std::isnan(student_t_quantile(1.0, 3)));
  EXPECT_TRUE(std::isnan(student_t_quantile(0.975, 0)));
}

TEST(StudyEnsembleStats, MeanSdAndTIntervalOfKnownData) {
  // {2,4,4,4,5,5,7,9}: mean 5, Σ(x − 5)² = 32, sd = sqrt(32/7).
  const SampleStats s = sample_stats({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7), 1e-12);
  EXPECT_NEAR(s.se, std::sqrt(32.0 / 7) / std::sqrt(8.0), 1e-12);
  EXPECT_NEAR(s.half_width, 2.364624 * s.se, 1e-6);  // t_{0.975,7}
  EXPECT_NEAR(s.low, 5 - s.half_width, 1e-12);
  EXPECT_NEAR(s.high, 5 + s.half_width, 1e-12);
  // Four values, 3 dof: {1, 2, 3, 4}: mean 2.5, sd sqrt(5/3), hw 3.182446·sd/2.
  const SampleStats f = sample_stats({1, 2, NAN, 3, 4});  // NaN left out
  EXPECT_EQ(f.n, 4);
  EXPECT_NEAR(f.half_width, 3.182446 * std::sqrt(5.0 / 3) / 2, 1e-6);
}

TEST(StudyEnsembleStats, OneValueHasNoInterval) {
  const SampleStats one = sample_stats({0.47});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 0.47);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_TRUE(std::isnan(one.half_width));
  EXPECT_TRUE(std::isnan(one.low));
  const SampleStats none = sample_stats({NAN});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
}

TEST(StudyEnsembleStats, SlopeIntervalOfATextbookFit) {
  // x = 1..5, y = {2,4,5,4,5}: b = 0.6, a = 2.2, RSS = 2.4, Sxx = 10, se = sqrt(0.8/10).
  const SlopeFit f = fit_slope({1, 2, 3, 4, 5}, {2, 4, 5, 4, 5});
  EXPECT_EQ(f.n, 5);
  EXPECT_EQ(f.dof, 3);
  EXPECT_NEAR(f.slope, 0.6, 1e-12);
  EXPECT_NEAR(f.intercept, 2.2, 1e-12);
  EXPECT_NEAR(f.se_slope, std::sqrt(0.08), 1e-12);
  EXPECT_NEAR(f.low, 0.6 - 3.182446 * std::sqrt(0.08), 1e-6);
  EXPECT_NEAR(f.high, 0.6 + 3.182446 * std::sqrt(0.08), 1e-6);
}

TEST(StudyEnsembleStats, SlopeIntervalOnSeedsWithKnownScatter) {
  // Two seeds per D3 at ±δ around y = 0.4 + 1.5·D3: slope exactly 1.5, RSS = 8δ²,
  // Sxx = 2·Σ(D3 − 0.09)² over D3 = 0, 0.06, 0.12, 0.18, dof 6.
  const double d = 0.01;
  std::vector<double> x, y;
  for (double d3 : {0.0, 0.06, 0.12, 0.18})
    for (int s : {-1, 1}) {
      x.push_back(d3);
      y.push_back(0.4 + 1.5 * d3 + s * d);
    }
  const SlopeFit f = fit_slope(x, y);
  const double sxx = 2 * (0.09 * 0.09 + 0.03 * 0.03 + 0.03 * 0.03 + 0.09 * 0.09);
  const double se = std::sqrt(8 * d * d / 6 / sxx);
  EXPECT_NEAR(f.slope, 1.5, 1e-12);
  EXPECT_NEAR(f.se_slope, se, 1e-12);
  EXPECT_NEAR(f.high - f.slope, 2.446912 * se, 1e-6);  // t_{0.975,6}
  EXPECT_EQ(sign_verdict(f.low, f.high, +1), Verdict::holds);
  EXPECT_EQ(sign_verdict(f.low, f.high, -1), Verdict::does_not_hold);
  // Too few points or a single x: no interval.
  EXPECT_TRUE(std::isnan(fit_slope({0, 1}, {0, 1}).low));
  EXPECT_NEAR(fit_slope({0, 1}, {0, 1}).slope, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(fit_slope({1, 1, 1}, {0, 1, 2}).slope));
}

TEST(StudyEnsembleStats, SlopeIntervalCoversTheTrueSlopeNinetyFivePercentOfTheTime) {
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0, 0.05);
  int covered = 0;
  const int trials = 4000;
  for (int k = 0; k < trials; ++k) {
    std::vector<double> x, y;
    for (double d3 : {0.0, 0.02, 0.06, 0.12, 0.18}) {
      x.push_back(d3);
      y.push_back(0.5 + 0.8 * d3 + noise(rng));
    }
    const SlopeFit f = fit_slope(x, y);  // 3 dof: the t quantile matters (normal: 81 %)
    covered += f.low <= 0.8 && 0.8 <= f.high;
  }
  EXPECT_NEAR(double(covered) / trials, 0.95, 0.012);
}

TEST(StudyEnsembleStats, WelchIntervalWithEqualVariancesIsThePooledOne) {
  // Equal n and variances: Welch's dof = 2n − 2 and the interval is the pooled t one.
  const DifferenceInterval d = welch_difference({4, 5, 6}, {1, 2, 3});
  EXPECT_NEAR(d.difference, 3.0, 1e-12);
  EXPECT_NEAR(d.dof, 4.0, 1e-12);
  EXPECT_NEAR(d.high - d.difference, 2.776445 * std::sqrt(2.0 / 3), 1e-6);
  // Unequal variances: the dof fall between min(n) − 1 and n_a + n_b − 2.
  const DifferenceInterval u = welch_difference({10, 12, 14}, {1, 2, 3, 4, 5});
  EXPECT_GT(u.dof, 2.0);
  EXPECT_LT(u.dof, 6.0);
  EXPECT_EQ(sign_verdict(u.low, u.high, +1), Verdict::holds);
  EXPECT_TRUE(std::isnan(welch_difference({1}, {1, 2}).low));
}

TEST(StudyEnsembleStats, VerdictRules) {
  EXPECT_EQ(sign_verdict(0.1, 0.3, +1), Verdict::holds);
  EXPECT_EQ(sign_verdict(-0.3, -0.1, +1), Verdict::does_not_hold);
  EXPECT_EQ(sign_verdict(-0.1, 0.3, +1), Verdict::not_resolved);
  EXPECT_EQ(sign_verdict(-0.3, -0.1, -1), Verdict::holds);
  EXPECT_EQ(sign_verdict(0.1, 0.3, -1), Verdict::does_not_hold);
  EXPECT_EQ(sign_verdict(NAN, NAN, +1), Verdict::not_tested);
  EXPECT_EQ(bound_verdict(0.02, 0.05, 0.1), Verdict::holds);
  EXPECT_EQ(bound_verdict(0.12, 0.2, 0.1), Verdict::does_not_hold);
  EXPECT_EQ(bound_verdict(0.05, 0.12, 0.1), Verdict::not_resolved);
  EXPECT_EQ(bound_verdict(NAN, NAN, 0.1), Verdict::not_tested);
}
