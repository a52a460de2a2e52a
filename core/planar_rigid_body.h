#pragma once
// A rigid body in the plane: centre x, angle θ, velocities v, ω, mass m, polar moment of
// inertia I about the centre, and the velocity-Verlet steps that advance it from the net
// force F and torque T (docs/fix_fdem_rigid2d.md). A sphere of the body sits at
// x + R(θ)·d, d its offset in the body frame; it moves with v + ω ẑ × R(θ)·d.
// Small inline functions: fix fdem/rigid2d calls them once per body or sphere and step.
#include "core/periodic.h"

#include <Eigen/Core>

#include <cmath>

namespace fdem {

struct PlanarBody {
  Eigen::Vector2d x{0, 0}, v{0, 0};
  double theta = 0.0, omega = 0.0;
  double mass = 0.0, inertia = 0.0;
  Eigen::Vector2d force{0, 0};
  double torque = 0.0;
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

// R(θ)·d with c = cos θ, s = sin θ.
inline Eigen::Vector2d rotate(double c, double s, const Eigen::Vector2d& d) {
  return {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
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
