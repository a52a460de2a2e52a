// Cundall's local damping (core/local_damping.h) against motions with known answers.
#include "core/local_damping.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fdem;

namespace {

// n steps as the run makes them: opening half kick and drift, the load, closing half kick,
// then the damping.
template <class Load>
void damped_verlet(PlanarBody& b, double alpha, double dt, int n, Load load) {
  for (int k = 0; k < n; ++k) {
    half_kick(b, 0.5 * dt);
    drift(b, dt);
    load(b);
    half_kick(b, 0.5 * dt);
    add_local_damping(b, alpha, 0.5 * dt);
  }
}

PlanarBody body_at_rest() {
  PlanarBody b;
  b.mass = 2e-3;
  b.inertia = 5e-8;
  return b;
}

}  // namespace

TEST(LocalDamping, ForceOpposesEachMovingComponentAndSparesOneAtRest) {
  EXPECT_DOUBLE_EQ(local_damping_force(0.3, 2.0, 1e-6), -0.6);
  EXPECT_DOUBLE_EQ(local_damping_force(0.3, -2.0, 1e-6), -0.6);  // |F|, against v
  EXPECT_DOUBLE_EQ(local_damping_force(0.3, 2.0, -1e-6), 0.6);
  EXPECT_EQ(local_damping_force(0.3, 2.0, 0.0), 0.0);
}

TEST(LocalDamping, ForceAlongTheMotionIsScaledByOneMinusAlpha) {
  // A constant force along a moving body's velocity (and a torque along ω) accelerates it
  // as (1 − α) F / m, against it as (1 + α) F / m: v is linear in time, so exactly.
  const double alpha = 0.2, dt = 1e-6, f = 3e-3, t = 2e-7;
  const int n = 1000;
  PlanarBody b = body_at_rest();
  b.v = {0.1, -0.1};
  b.omega = 0.5;
  const auto load = [&](PlanarBody& p) {
    p.force = {f, f};
    p.torque = t;
  };
  load(b);
  b.force = {(1 - alpha) * f, (1 + alpha) * f};  // the damped force of a step before
  b.torque = (1 - alpha) * t;
  damped_verlet(b, alpha, dt, n, load);
  EXPECT_NEAR(b.v.x(), 0.1 + (1 - alpha) * f / b.mass * n * dt, 1e-12);
  EXPECT_NEAR(b.v.y(), -0.1 + (1 + alpha) * f / b.mass * n * dt, 1e-12);
  EXPECT_NEAR(b.omega, 0.5 + (1 - alpha) * t / b.inertia * n * dt, 1e-9);
}

TEST(LocalDamping, OscillatorLosesTheKnownShareOfItsAmplitudePerHalfCycle) {
  // A spring F = −kx: moving in, the damping leaves the stiffness k(1 − α); moving out,
  // it makes it k(1 + α). From rest at A, the far turning point is A·√((1 − α)/(1 + α)).
  const double alpha = 0.1, k = 50.0, amplitude = 1e-4;
  PlanarBody b = body_at_rest();
  const double dt = 2e-3 * std::sqrt(b.mass / k);
  b.x = {amplitude, 0};
  const auto spring = [&](PlanarBody& p) { p.force = {-k * p.x.x(), 0}; };
  spring(b);
  double far = 0.0;
  bool moved_left = false;
  for (int step = 0; step < 200000; ++step) {
    const double v_before = b.v.x();
    damped_verlet(b, alpha, dt, 1, spring);
    if (v_before < 0.0) moved_left = true;
    if (moved_left && b.v.x() >= 0.0) {  // the turning point on the far side
      far = -b.x.x();
      break;
    }
  }
  ASSERT_GT(far, 0.0);
  EXPECT_NEAR(far / amplitude, std::sqrt((1 - alpha) / (1 + alpha)), 2e-3);
}
