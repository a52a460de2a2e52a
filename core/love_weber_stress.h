#pragma once
// Love–Weber stress of a periodic cell with body-centroid branch vectors
// (docs/method.md §8): σ_ij = (1/(A t)) Σ_c f_i^c l_j^c.
#include "core/contact.h"
#include <Eigen/Core>

namespace fdem {

// Returns the stress (Pa) of the contacts in a cell of area `area` (Lx·Ly) and
// thickness t, COMPRESSION POSITIVE (soil-mechanics convention: a repulsive force on q
// from p is parallel to the branch p→q). Not symmetrised: the antisymmetric part is a check.
Eigen::Matrix2d love_weber_stress(const ContactList& contacts, double area, double thickness);

// 2D invariants of a compression-positive stress: p = (σ1+σ2)/2, q = (σ1−σ2)/2.
struct StressInvariants {
  double p = 0.0;
  double q = 0.0;
};
StressInvariants stress_invariants(const Eigen::Matrix2d& sigma);

}  // namespace fdem
