#include "liggghts_plugin/box_servo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

TEST(BoxServo, ShrinksWhenStressTooLowAndGrowsWhenTooHigh) {
  fdem::StressServo s({1e6, 2.0, 0.5, 0.0});
  EXPECT_LT(s.update(0.9e6, 1e-3), 0.0);
  EXPECT_GT(s.update(1.1e6, 1e-3), 0.0);
  EXPECT_DOUBLE_EQ(s.update(1e6, 1e-3), 0.0);
  EXPECT_NEAR(s.update(1.05e6, 1e-3), 2.0 * 0.05, 1e-12);
}

TEST(BoxServo, RateIsClampedToMaximum) {
  fdem::StressServo s({1e6, 2.0, 0.5, 0.0});
  EXPECT_DOUBLE_EQ(s.update(0.0, 1e-3), -0.5);
  EXPECT_DOUBLE_EQ(s.update(1e9, 1e-3), 0.5);
}

// A plant that dilates at a steady rate d: dσ/dt = E σt (rate_needed − rate) with
// rate_needed = d. A proportional servo keeps the error d/gain; PI removes it.
double steady_error(double integral_time) {
  const double target = 1e6, E = 100.0, d = 0.2, dt = 1e-5;
  fdem::StressServo s({target, 5.0, 1.0, integral_time});
  double sigma = target, rate = 0.0;
  for (int k = 0; k < 200000; ++k) {
    sigma += E * target * (d - rate) * dt;
    rate = s.update(sigma, dt);
  }
  return std::fabs(sigma / target - 1.0);
}

TEST(BoxServo, IntegralActionRemovesSteadyError) {
  EXPECT_NEAR(steady_error(0.0), 0.2 / 5.0, 1e-3);
  EXPECT_LT(steady_error(0.05), 1e-4);
}

TEST(BoxServo, IntegralIsBoundedByMaximumRate) {
  fdem::StressServo s({1e6, 2.0, 0.5, 1e-3});
  for (int k = 0; k < 1000; ++k) s.update(0.0, 1e-3);
  EXPECT_DOUBLE_EQ(s.integral(), -0.5);
}

TEST(BoxServo, LooseRateHoldsOnlyBelowTheLoadBearingFraction) {
  fdem::StressServo s({1e6, 2.0, 1.0, 1e-3, 50.0});
  EXPECT_DOUBLE_EQ(s.update(0.0, 1e-3), -50.0);
  EXPECT_DOUBLE_EQ(s.update(0.999 * fdem::kLoadBearingFraction * 1e6, 1e-3), -50.0);
  EXPECT_DOUBLE_EQ(s.integral(), 0.0);  // no wind-up while loose
  EXPECT_DOUBLE_EQ(s.update(1.001 * fdem::kLoadBearingFraction * 1e6, 1e-3), -1.0);
  fdem::StressServo off({1e6, 2.0, 1.0, 0.0});
  EXPECT_DOUBLE_EQ(off.update(0.0, 1e-3), -1.0);
}

// A loose sample: no stress until the axis has shrunk by `gap`, then a linear rise of
// modulus E (relative to the target). Evaluations until the servo holds the target
// within 0.5 %, and the largest stress on the way.
struct LooseStart { int evaluations; double peak; };
LooseStart consolidate_loose(double loose_rate) {
  const double target = 1e6, E = 230.0, gap = 0.1, dt = 6.4e-6;
  fdem::StressServo s({target, 50.0, 5.0, 0.0, loose_rate});
  double strain = 0.0, sigma = 0.0, peak = 0.0;
  for (int k = 0; k < 1000000; ++k) {
    strain -= s.update(sigma, dt) * dt;
    sigma = E * target * std::max(0.0, strain - gap);
    peak = std::max(peak, sigma);
    if (std::fabs(sigma / target - 1.0) < 0.005) return {k + 1, peak};
  }
  return {-1, peak};
}

TEST(BoxServo, LooseRateClosesTheGapsWithoutOvershootingTheTarget) {
  const LooseStart servo = consolidate_loose(0.0), loose = consolidate_loose(50.0);
  ASSERT_GT(servo.evaluations, 0);
  ASSERT_GT(loose.evaluations, 0);
  EXPECT_LT(loose.evaluations, servo.evaluations / 5);
  EXPECT_LT(loose.peak, 1.005e6);
}

TEST(AffineMap, KeepsFractionalCoordinateAndDistancesScale) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double lo = 0.0, L = 0.2, L2 = 0.2 * (1.0 - 1e-5);
  for (int k = 0; k < 100; ++k) {
    const double a = u(rng) * L, b = u(rng) * L;
    const double a2 = fdem::affine_map(a, lo, L, lo, L2), b2 = fdem::affine_map(b, lo, L, lo, L2);
    EXPECT_NEAR((a2 - lo) / L2, (a - lo) / L, 1e-15);
    EXPECT_NEAR(b2 - a2, (b - a) * L2 / L, 1e-16);
  }
  EXPECT_DOUBLE_EQ(fdem::affine_map(0.3, 0.1, 1.0, 0.2, 2.0), 0.2 + 0.2 * 2.0);
}

}  // namespace
