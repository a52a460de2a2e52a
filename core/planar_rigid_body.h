#pragma once
// A rigid body in the plane: centre x, angle θ, velocities v, ω, mass m, polar moment of
// inertia I about the centre, and the velocity-Verlet steps that advance it from the net
// force F and torque T (docs/fix_fdem_rigid2d.md). A sphere of the body sits at
// x + R(θ)·d, d its offset in the body frame; it moves with v + ω ẑ × R(θ)·d.
// The record and the steps fix fdem/rigid2d (its body table) and fix fdem/nve/disc (each
// sphere as its own body) run: small inline functions, called once per body or sphere and
// step. Their floating-point operations are in the order of the runs whose results are
// committed (results/): reordering them changes every run's bits.
#include "core/periodic.h"

#include <Eigen/Core>

#include <cmath>

namespace fdem {

struct PlanarBody {
  Eigen::Vector2d x{0, 0}, v{0, 0};
  double theta = 0.0, omega = 0.0;
  double mass = 0.0, inertia = 0.0;
  Eigen::Vector2d force{0, 0};  // net force and torque of the step
  double torque = 0.0;
  double cos_theta = 1.0, sin_theta = 0.0;  // R(θ) as of the last set_rotation
};

// v, ω by `dt_half` of the force and torque (a half kick of velocity Verlet).
inline void half_kick(PlanarBody& b, double dt_half) {
  b.v += (dt_half / b.mass) * b.force;
  b.omega += dt_half * b.torque / b.inertia;
}

// x, θ by `dt` of the velocities.
inline void drift(PlanarBody& b, double dt) {
  b.x += dt * b.v;
  b.theta += dt * b.omega;
}

// cos θ, sin θ for the spheres' placement (once per body and step, not per sphere).
inline void set_rotation(PlanarBody& b) {
  b.cos_theta = std::cos(b.theta);
  b.sin_theta = std::sin(b.theta);
}

// A force f and torque t added to the body after the closing half kick of a step: the
// kick's share (dt_half of them) goes into the velocities now, the stored force and torque
// carry the rest into the next step's opening kick (velocity Verlet with f, t in the step's
// force).
inline void add_after_closing_kick(PlanarBody& b, const Eigen::Vector2d& f, double t,
                                   double dt_half) {
  b.v += dt_half * f / b.mass;
  b.force += f;
  b.torque += t;
  b.omega += dt_half * t / b.inertia;
}

// R(θ)·d with c = cos θ, s = sin θ.
inline Eigen::Vector2d rotate(double c, double s, const Eigen::Vector2d& d) {
  return {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
}

// The offset d (body frame) of a sphere of body b in the world frame, R(θ)·d, with the
// rotation of the last set_rotation.
inline Eigen::Vector2d to_world(const PlanarBody& b, const Eigen::Vector2d& d) {
  return rotate(b.cos_theta, b.sin_theta, d);
}

// Velocity of the body point at offset r (world frame) from the centre: v + ω ẑ × r.
inline Eigen::Vector2d point_velocity(const Eigen::Vector2d& v, double omega,
                                      const Eigen::Vector2d& r) {
  return {v.x() - omega * r.y(), v.y() + omega * r.x()};
}

// z component of r × f: the torque about the centre of a force f applied at offset r.
inline double torque_about_centre(const Eigen::Vector2d& r, const Eigen::Vector2d& f) {
  return r.x() * f.y() - r.y() * f.x();
}

// The periodic image p + k·len (k integer) nearest `near`: where a sphere goes when its
// body moves, so that it never jumps by a box length between two neighbour-list builds
// (LAMMPS wraps atoms only then).
inline double image_nearest(double p, double near, double len) {
  return p + periods_in(near - p, len) * len;
}

}  // namespace fdem
