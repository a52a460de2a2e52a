#pragma once
// Contact-normal fabric (docs/method.md §9) and the second-order
// anisotropy (magnitude, principal direction) of a symmetric 2D deviator, which the
// force anisotropies (force_anisotropy.h) share.
#include "core/contact.h"
#include <Eigen/Core>

namespace fdem {

// A second-order anisotropy: tensor a_ij (symmetric, traceless), magnitude
// a = sqrt(½ a_ij a_ij) and the major principal direction in radians, in (−π/2, π/2],
// measured counter-clockwise from +x. Then a_ij n_i n_j = a cos 2(θ − direction).
struct Anisotropy {
  Eigen::Matrix2d tensor = Eigen::Matrix2d::Zero();
  double magnitude = 0.0;
  double direction = 0.0;  // 0 when magnitude is 0
};

// Symmetric deviatoric part of m: ½(m + mᵀ) − ½ tr(m) I.
Eigen::Matrix2d symmetric_deviator(const Eigen::Matrix2d& m);

// Anisotropy of a_ij = scale · symmetric_deviator(m).
Anisotropy anisotropy_of(const Eigen::Matrix2d& m, double scale);

// φ_ij = (1/N_c) Σ_c n_i n_j; zero for no contacts.
Eigen::Matrix2d fabric_tensor(const ContactList& contacts);

// a^c_ij = 4 φ'_ij, so E(θ) = (1/2π)[1 + a_c cos 2(θ − θ_c)].
Anisotropy fabric_anisotropy(const ContactList& contacts);

// 2π E(n) = 1 + a^c_kl n_k n_l: the relative contact density in the direction n, by which
// the force estimators divide.
double relative_contact_density(const Anisotropy& fabric, const Eigen::Vector2d& n);

}  // namespace fdem
