#pragma once
// Cundall's local non-viscous damping of a body in the plane (docs/fix_fdem_damping.md):
// each component of the net force (and the torque) gets a force alpha·|F| opposing the
// velocity component (ω for the torque), zero where that component is at rest. Used by
// fix fdem/damping over the bodies of any integrator.
#include "core/planar_rigid_body.h"

#include <Eigen/Core>

#include <cmath>

namespace fdem {

// The damping force of one component: −alpha·|f| against the sign of v, 0 for v = 0.
inline double local_damping_force(double alpha, double f, double v) {
  return v > 0.0 ? -alpha * std::fabs(f) : (v < 0.0 ? alpha * std::fabs(f) : 0.0);
}

// Body b damped after the step's closing half kick (dt_half = ½ dt in force units): the
// damping of the net force and torque is added to both half kicks, as damping the force.
inline void add_local_damping(PlanarBody& b, double alpha, double dt_half) {
  const Eigen::Vector2d f{local_damping_force(alpha, b.force.x(), b.v.x()),
                          local_damping_force(alpha, b.force.y(), b.v.y())};
  add_after_closing_kick(b, f, local_damping_force(alpha, b.torque, b.omega), dt_half);
}

}  // namespace fdem
