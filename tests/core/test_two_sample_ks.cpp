// The two-sample Kolmogorov–Smirnov test (core/two_sample_ks.h) against known values.
#include "core/two_sample_ks.h"

#include <gtest/gtest.h>

#include <random>

namespace {

TEST(TwoSampleKs, TheKolmogorovDistributionAtItsTabulatedPoints) {
  // Q(1.358) = 0.05 and Q(1.628) = 0.01: the classic 5 % and 1 % critical values.
  EXPECT_NEAR(fdem::kolmogorov_q(1.358), 0.050, 5e-4);
  EXPECT_NEAR(fdem::kolmogorov_q(1.628), 0.010, 2e-4);
  EXPECT_NEAR(fdem::kolmogorov_q(0.5), 0.9639, 1e-4);
  EXPECT_DOUBLE_EQ(fdem::kolmogorov_q(0.0), 1.0);
}

TEST(TwoSampleKs, TheStatisticIsTheLargestGapOfTheDistributionFunctions) {
  // a = {1,2,3,4}, b = {3,4,5,6}: after 2, F_a = 0.5 and F_b = 0: D = 0.5.
  const auto r = fdem::two_sample_ks({1, 2, 3, 4}, {3, 4, 5, 6});
  EXPECT_DOUBLE_EQ(r.statistic, 0.5);
  EXPECT_EQ(r.n, 4);
  EXPECT_DOUBLE_EQ(fdem::two_sample_ks({1, 2, 3}, {1, 2, 3}).statistic, 0.0);
  EXPECT_DOUBLE_EQ(fdem::two_sample_ks({1, 2}, {5, 6, NAN}).statistic, 1.0);
  EXPECT_THROW(fdem::two_sample_ks({}, {1}), std::invalid_argument);
}

TEST(TwoSampleKs, SameDistributionIsRarelyRejectedAShiftedOneAlways) {
  std::mt19937 g(7);
  std::normal_distribution<double> n01(0, 1), shifted(0.5, 1);
  int rejected = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> a(300), b(300);
    for (double& x : a) x = n01(g);
    for (double& x : b) x = n01(g);
    rejected += fdem::two_sample_ks(a, b).rejects();
  }
  // About 5 % at the 5 % level (binomial sd 1.5 %); the asymptotic test is conservative.
  EXPECT_LT(rejected, 20);
  EXPECT_GT(rejected, 1);
  std::vector<double> a(300), b(300);
  for (double& x : a) x = n01(g);
  for (double& x : b) x = shifted(g);
  EXPECT_TRUE(fdem::two_sample_ks(a, b).rejects(0.001));
}

}  // namespace
