#include "core/hysteresis_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace {

// One period of a Kelvin–Voigt solid, q = E ε + η dε/dt with ε = A sin ωt, sampled at n
// points (n a multiple of 4: the strain extremes are samples).
std::vector<Eigen::Vector2d> kelvin_voigt_loop(double E, double eta, double A, double omega, int n) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * M_PI / omega * i / n;
    points.emplace_back(A * std::sin(omega * t), E * A * std::sin(omega * t) + eta * A * omega * std::cos(omega * t));
  }
  return points;
}

}  // namespace

// W_d = π η ω A², W_s = ½ E A² (the secant through the strain extremes), D = η ω / (2E).
TEST(HysteresisLoop, KelvinVoigtEllipseGivesItsDampingRatio) {
  const double E = 2e8, eta = 3e5, A = 1e-3, omega = 50.0;
  const auto loop = fdem::hysteresis_loop(kelvin_voigt_loop(E, eta, A, omega, 4000));
  const double trapezoid = 1e-5;  // relative error of the sampled area, O((2π/n)²)
  EXPECT_NEAR(loop.dissipated, M_PI * eta * omega * A * A, trapezoid * M_PI * eta * omega * A * A);
  EXPECT_NEAR(loop.stored, 0.5 * E * A * A, 1e-12 * E * A * A);
  EXPECT_NEAR(loop.damping_ratio, eta * omega / (2 * E), trapezoid * eta * omega / (2 * E));
  EXPECT_DOUBLE_EQ(loop.strain_max, A);
  EXPECT_DOUBLE_EQ(loop.strain_min, -A);
}

// The sense of the loop is the test's: a loop run backwards (anticlockwise) gives energy back.
TEST(HysteresisLoop, AnticlockwiseLoopHasANegativeArea) {
  auto points = kelvin_voigt_loop(1.0, 0.1, 1.0, 1.0, 400);
  std::reverse(points.begin(), points.end());
  EXPECT_LT(fdem::hysteresis_loop(points).dissipated, 0.0);
}

// An elastic response loads and unloads along one line: no area, no damping.
TEST(HysteresisLoop, ElasticResponseHasNoDamping) {
  const auto loop = fdem::hysteresis_loop(kelvin_voigt_loop(1e8, 0.0, 1e-4, 1.0, 400));
  EXPECT_NEAR(loop.damping_ratio, 0.0, 1e-12);
  EXPECT_GT(loop.stored, 0.0);
}

// A parallelogram loop (loading and unloading on lines of one stiffness, yielding at ±1 in
// between, as a linear-hardening material): W_d = its area 2; the secant joins the strain
// extremes (−1, −1) and (1, 1): W_s = ½·1·1, D = 2/(4π·½) = 1/π.
TEST(HysteresisLoop, ParallelogramLoop) {
  const std::vector<Eigen::Vector2d> loop_points = {{-1, -1}, {0, 1}, {1, 1}, {0, -1}};
  const auto loop = fdem::hysteresis_loop(loop_points);
  EXPECT_DOUBLE_EQ(loop.dissipated, 2.0);
  EXPECT_DOUBLE_EQ(loop.stored, 0.5);
  EXPECT_DOUBLE_EQ(loop.damping_ratio, 1.0 / M_PI);
}

TEST(HysteresisLoop, TooFewPointsAreRefused) {
  EXPECT_THROW(fdem::hysteresis_loop({{0, 0}, {1, 1}}), std::invalid_argument);
  EXPECT_TRUE(std::isnan(fdem::hysteresis_loop({{0, 0}, {0, 1}, {0, 2}}).damping_ratio));
}
