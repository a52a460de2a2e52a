// Curve features on analytic curves whose answers are known in closed form.
#include "postproc/study/curve_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fdem::study;

namespace {

Series linspace(double a, double b, int n) {
  Series x(n);
  for (int i = 0; i < n; ++i) x[i] = a + (b - a) * i / (n - 1);
  return x;
}

template <class F>
Series map(const Series& x, F f) {
  Series y;
  for (double v : x) y.push_back(f(v));
  return y;
}

}  // namespace

TEST(StudyCurveMetrics, PeakAndWhereItIs) {
  const Series x = linspace(0, 0.3, 301);
  const Series y = map(x, [](double e) { return e * std::exp(1 - e / 0.05) / 0.05; });
  EXPECT_NEAR(peak(y), 1.0, 1e-6);
  EXPECT_NEAR(x_at_peak(x, y), 0.05, 1e-3);
}

TEST(StudyCurveMetrics, NaNSamplesAreSkipped) {
  const Series x{0, 1, 2, 3};
  const Series y{1, NAN, 5, 2};
  EXPECT_EQ(peak(y), 5);
  EXPECT_EQ(x_at_peak(x, y), 2);
  EXPECT_TRUE(std::isnan(peak({NAN, NAN})));
  EXPECT_EQ(last_value({1, 2, NAN}), 2);
}

TEST(StudyCurveMetrics, TailWindowIsTheLastFractionOfStrain) {
  const Series x = linspace(0, 1, 11);  // 0, 0.1, ..., 1
  const auto w = tail_window(x, 0.2);
  EXPECT_EQ(w.begin, 8u);  // 0.8, 0.9, 1.0
  EXPECT_EQ(w.end, 11u);
  const Series y = map(x, [](double e) { return 3 * e; });
  EXPECT_NEAR(tail_mean(x, y, 0.2), 2.7, 1e-12);
  EXPECT_NEAR(tail_stddev(x, y, 0.2), 0.3, 1e-12);
}

TEST(StudyCurveMetrics, TailSlopeIsTheLeastSquaresSlope) {
  const Series x = linspace(0, 0.3, 61);
  // Slope −0.4 in the tail, something else before it.
  const Series y = map(x, [](double e) { return e < 0.2 ? 0.01 * e : 0.002 - 0.4 * (e - 0.2); });
  EXPECT_NEAR(tail_slope(x, y, 0.2), -0.4, 1e-9);
}

TEST(StudyCurveMetrics, SecantSlopeInterpolatesBetweenSamples) {
  const Series x{0, 0.001, 0.003, 0.01};
  const Series y{0, 2e5, 4e5, 5e5};
  // y(0.002) = 3e5 by linear interpolation.
  EXPECT_NEAR(secant_slope(x, y, 0.002), 1.5e8, 1e-3);
  EXPECT_TRUE(std::isnan(secant_slope(x, y, 0.02)));  // beyond the data: no guess
  EXPECT_TRUE(std::isnan(interpolate_at(x, y, -1)));
}

TEST(StudyCurveMetrics, FirstCrossingInterpolates) {
  const Series x{0, 1, 2, 3};
  const Series y{0, 0.5, 1.0, 1.0};
  EXPECT_NEAR(first_crossing(x, y, 0.9), 1.8, 1e-12);
  EXPECT_EQ(first_crossing(x, y, 0.0), 0.0);
  EXPECT_TRUE(std::isnan(first_crossing(x, y, 2.0)));
}

TEST(StudyCurveMetrics, RmsDifference) {
  EXPECT_NEAR(rms_difference({1, 2, 3}, {1, 2, 5}), std::sqrt(4.0 / 3), 1e-12);
  EXPECT_NEAR(rms_difference({1, NAN}, {2, 0}), 1.0, 1e-12);
}
