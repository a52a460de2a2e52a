// The planar rigid-body steps of fix fdem/rigid2d and fix fdem/nve/disc against motions
// with known answers, and against the arithmetic of the committed runs.
#include "core/planar_rigid_body.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fdem;

namespace {

// n velocity-Verlet steps with the force and torque given by `load` (body → F, T).
template <class Load>
void verlet(PlanarBody& b, double dt, int n, Load load) {
  load(b);
  for (int k = 0; k < n; ++k) {
    half_kick(b, 0.5 * dt);
    drift(b, dt);
    load(b);
    half_kick(b, 0.5 * dt);
  }
}

PlanarBody grain() {
  PlanarBody b;
  b.x = {0.01, -0.02};
  b.v = {0.3, 0.1};
  b.theta = 0.4;
  b.omega = -2.0;
  b.mass = 3e-3;
  b.inertia = 4e-8;
  return b;
}

}  // namespace

TEST(PlanarRigidBody, ConstantForceAndTorqueAreIntegratedExactly) {
  // Velocity Verlet is exact for a constant load: x = x0 + v0 t + F t² / 2m, and so for θ.
  PlanarBody b = grain();
  const PlanarBody b0 = b;
  const Eigen::Vector2d f(2e-3, -5e-3);
  const double torque = 3e-7, dt = 1e-4;
  const int n = 1000;
  verlet(b, dt, n, [&](PlanarBody& p) { p.force = f; p.torque = torque; });
  const double t = n * dt;
  const Eigen::Vector2d x = b0.x + b0.v * t + 0.5 * t * t / b0.mass * f;
  EXPECT_NEAR((b.x - x).norm(), 0.0, 1e-12 * x.norm() + 1e-15);
  EXPECT_NEAR(b.theta, b0.theta + b0.omega * t + 0.5 * t * t * torque / b0.inertia, 1e-10);
  EXPECT_NEAR(b.omega, b0.omega + t * torque / b0.inertia, 1e-9);
}

TEST(PlanarRigidBody, TorsionalOscillatorKeepsItsEnergyAndPeriod) {
  // T = −κ θ: period 2π √(I/κ); Verlet keeps the energy within O(dt²) without drift.
  PlanarBody b = grain();
  b.theta = 0.2;
  b.omega = 0.0;
  const double kappa = 1e-5, period = 2 * M_PI * std::sqrt(b.inertia / kappa);
  const double dt = period / 2000;
  const auto energy = [&](const PlanarBody& p) {
    return 0.5 * p.inertia * p.omega * p.omega + 0.5 * kappa * p.theta * p.theta;
  };
  const double e0 = energy(b);
  double worst = 0.0;
  PlanarBody p = b;
  auto load = [&](PlanarBody& q) { q.force.setZero(); q.torque = -kappa * q.theta; };
  load(p);
  for (int k = 0; k < 20000; ++k) {
    verlet(p, dt, 1, load);
    worst = std::max(worst, std::fabs(energy(p) / e0 - 1.0));
  }
  EXPECT_LT(worst, 1e-5);
  // Ten periods later the angle is back where it started.
  EXPECT_NEAR(p.theta, b.theta, 1e-4 * b.theta);
}

TEST(PlanarRigidBody, SphereVelocityIsTheRateOfItsPosition) {
  // d/dt [x + R(θ) d] = v + ω ẑ × R(θ) d: compare with a central difference.
  const PlanarBody b = grain();
  const Eigen::Vector2d d(2.5e-3, -1.0e-3);
  const double h = 1e-7;
  const auto at = [&](double t) {
    const double th = b.theta + b.omega * t;
    return Eigen::Vector2d(b.x + b.v * t + rotate(std::cos(th), std::sin(th), d));
  };
  const Eigen::Vector2d rate = (at(h) - at(-h)) / (2 * h);
  const Eigen::Vector2d v = point_velocity(b.v, b.omega, rotate(std::cos(b.theta),
                                                                std::sin(b.theta), d));
  EXPECT_NEAR((rate - v).norm(), 0.0, 1e-9);
}

// The steps are the arithmetic of the committed runs, operation for operation (fix
// fdem/rigid2d and fix fdem/nve/disc run them): any reordering changes every run's bits.
TEST(PlanarRigidBody, StepsAreTheCommittedRunsArithmeticBitForBit) {
  PlanarBody b = grain();
  b.force = {2e-3, -5e-3};
  b.torque = 3e-7;
  const double dtf = 0.5e-6, dt = 1e-6;
  const double dtfm = dtf / b.mass;
  const double vx = b.v.x() + dtfm * b.force.x(), vy = b.v.y() + dtfm * b.force.y();
  const double w = b.omega + dtf * b.torque / b.inertia;
  half_kick(b, dtf);
  EXPECT_EQ(b.v.x(), vx);
  EXPECT_EQ(b.v.y(), vy);
  EXPECT_EQ(b.omega, w);
  const double x = b.x.x() + dt * b.v.x(), y = b.x.y() + dt * b.v.y();
  const double theta = b.theta + dt * b.omega;
  drift(b, dt);
  EXPECT_EQ(b.x.x(), x);
  EXPECT_EQ(b.x.y(), y);
  EXPECT_EQ(b.theta, theta);
  // fix fdem/damping's force after the closing kick (GrainBodies::add_after_final_kick).
  const Eigen::Vector2d f(1e-4, 2e-4);
  const double t = -4e-8;
  const double avx = b.v.x() + dtf * f.x() / b.mass, aw = b.omega + dtf * t / b.inertia;
  const double fx = b.force.x() + f.x(), tz = b.torque + t;
  add_after_closing_kick(b, f, t, dtf);
  EXPECT_EQ(b.v.x(), avx);
  EXPECT_EQ(b.omega, aw);
  EXPECT_EQ(b.force.x(), fx);
  EXPECT_EQ(b.torque, tz);
}

// A force added after the closing kick of a step is as if it had been part of the step's
// force: half of it in this step's kick, half in the next step's opening kick.
TEST(PlanarRigidBody, ForceAddedAfterTheClosingKickActsOnBothHalfKicks) {
  const double dtf = 0.5e-4;
  PlanarBody a = grain(), b = grain();
  a.force = {2e-3, -5e-3};
  a.torque = 3e-7;
  b.force = a.force + Eigen::Vector2d(1e-3, 4e-3);
  b.torque = a.torque - 1e-7;
  half_kick(a, dtf);
  add_after_closing_kick(a, {1e-3, 4e-3}, -1e-7, dtf);
  half_kick(b, dtf);
  EXPECT_NEAR((a.v - b.v).norm(), 0.0, 1e-15);
  EXPECT_NEAR(a.omega, b.omega, 1e-12);
  EXPECT_NEAR((a.force - b.force).norm(), 0.0, 1e-18);
  half_kick(a, dtf);
  half_kick(b, dtf);
  EXPECT_NEAR((a.v - b.v).norm(), 0.0, 1e-15);
}

TEST(PlanarRigidBody, SpheresAreRotatedByTheAngleOfTheLastSetRotation) {
  PlanarBody b = grain();
  b.theta = M_PI / 2;
  EXPECT_EQ(to_world(b, {1.0, 0.0}), Eigen::Vector2d(1.0, 0.0));  // not set yet: R = 1
  set_rotation(b);
  EXPECT_NEAR((to_world(b, {1.0, 0.0}) - Eigen::Vector2d(0.0, 1.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((to_world(b, {0.0, 2.0}) - Eigen::Vector2d(-2.0, 0.0)).norm(), 0.0, 1e-15);
}

TEST(PlanarRigidBody, TorqueOfAForceIsItsMomentArm) {
  EXPECT_DOUBLE_EQ(torque_about_centre({2.0, 0.0}, {0.0, 3.0}), 6.0);
  EXPECT_DOUBLE_EQ(torque_about_centre({0.0, 2.0}, {3.0, 0.0}), -6.0);
  EXPECT_DOUBLE_EQ(torque_about_centre({1.0, 1.0}, {1.0, 1.0}), 0.0);
}

TEST(PlanarRigidBody, SphereStaysInThePeriodicImageItWasIn) {
  const double len = 0.2;
  // The body centre wrapped through the boundary; the sphere stays next to where it was.
  EXPECT_NEAR(image_nearest(0.005, 0.198, len), 0.205, 1e-15);
  EXPECT_NEAR(image_nearest(0.195, -0.004, len), -0.005, 1e-15);
  EXPECT_EQ(image_nearest(0.1, 0.1001, len), 0.1);
  EXPECT_NEAR(image_nearest(0.1, 0.1 + 3 * len, len), 0.1 + 3 * len, 1e-15);
}
