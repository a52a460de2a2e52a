#include "core/undrained_path.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// An analytic undrained path of a medium-dense sample: p(ε) = p0 (1 − a ε + b ε²) falls to
// its minimum at ε* = a / (2b) and rises after; q grows throughout.
std::vector<fdem::PathPoint> contract_then_dilate(double p0, double a, double b, int n, double eps_end) {
  std::vector<fdem::PathPoint> path;
  for (int i = 0; i <= n; ++i) {
    const double e = eps_end * i / n;
    path.push_back({e, p0 * (1 - a * e + b * e * e), p0 * 10 * e});
  }
  return path;
}

}  // namespace

TEST(UndrainedPath, PhaseTransformationIsTheMinimumOfP) {
  const double p0 = 1e6, a = 4.0, b = 50.0;  // ε* = 0.04, p* = 0.92 p0
  const auto m = fdem::find_path_markers(contract_then_dilate(p0, a, b, 1000, 0.1), 0.02);
  ASSERT_TRUE(m.phase_transformation);
  EXPECT_NEAR(m.phase_transformation->eps_a, a / (2 * b), 1e-12);
  EXPECT_NEAR(m.phase_transformation->p, p0 * (1 - a * a / (4 * b)), 1e-6);
  EXPECT_FALSE(m.instability);  // q never drops
}

// A loose sample: q peaks and falls while p keeps falling (static liquefaction): the
// instability is the peak, and there is no phase transformation.
TEST(UndrainedPath, InstabilityIsThePeakOfQBeforeItDrops) {
  std::vector<fdem::PathPoint> path;
  const double p0 = 1e6;
  for (int i = 0; i <= 1000; ++i) {
    const double e = 0.1 * i / 1000;
    path.push_back({e, p0 * std::exp(-20 * e), p0 * 0.4 * std::sin(M_PI * e / 0.05) * (e < 0.05)});
  }
  const auto m = fdem::find_path_markers(path, 0.02);
  ASSERT_TRUE(m.instability);
  EXPECT_NEAR(m.instability->eps_a, 0.025, 1e-12);
  EXPECT_NEAR(m.instability->q, 0.4 * p0, 1e-6);
  EXPECT_FALSE(m.phase_transformation);
}

// Fluctuations below the tolerance (times p0) mark nothing; the path ends still contractive.
TEST(UndrainedPath, NoiseBelowTheToleranceMarksNothing) {
  std::vector<fdem::PathPoint> path;
  const double p0 = 1e6;
  for (int i = 0; i <= 1000; ++i) {
    const double e = 1e-4 * i, noise = 0.009 * p0 * ((i % 2) ? 1 : -1);
    path.push_back({e, p0 * (1 - e) + noise, p0 * e + noise});
  }
  const auto m = fdem::find_path_markers(path, 0.02);
  EXPECT_FALSE(m.phase_transformation);
  EXPECT_FALSE(m.instability);
}

// A dense sample dilates from the start: p never falls below p0, nothing to turn from.
TEST(UndrainedPath, PurelyDilativePathHasNoPhaseTransformation) {
  std::vector<fdem::PathPoint> path;
  for (int i = 0; i <= 100; ++i) path.push_back({0.001 * i, 1e6 * (1 + 0.01 * i), 1e5 * i});
  EXPECT_FALSE(fdem::find_path_markers(path, 0.02).phase_transformation);
}
