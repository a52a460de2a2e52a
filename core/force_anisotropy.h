#pragma once
// Directional force anisotropies (docs/method.md §10) from the tensorial estimators
// that divide by the contact density, so the result describes the mean force per
// direction and not the number of contacts in it:
//   F^n_ij = (1/N_c) Σ_c f^n n_i n_j / (1 + a^c_kl n_k n_l),  f̄0 = F^n_ii,
//   a^n_ij = 4 F^n'_ij / f̄0,
//   F^t_ij = (1/N_c) Σ_c f^t t_i n_j / (1 + a^c_kl n_k n_l),  a^t_ij = 4 sym(F^t)'_ij / f̄0.
// f^t t is the tangential part of the force vector, so F^t does not depend on which
// tangent orientation is chosen. Sign convention of θ_t (docs/method.md §10):
// with the counter-clockwise tangent t = (−sin θ, cos θ) the fitted distribution is
// f̄^t(θ) = −f̄0 a_t sin 2(θ − θ_t); the paper's "+" form holds for the clockwise
// tangent. This choice makes a^t coaxial with the stress when the tangential forces add
// to q, so that q/p ≈ ½(a_c + a_n + a_t) compares like with like.
// The estimators assume a_c < 1 (a non-negative contact density in every direction).
#include "core/contact.h"
#include "core/fabric.h"

namespace fdem {

struct ForceAnisotropy {
  double f0 = 0.0;    // f̄0, mean normal force over directions (N)
  Anisotropy normal;  // a_n, θ_n
  Anisotropy tangential;  // a_t, θ_t
};

// `fabric` must be fabric_anisotropy(contacts). All zero for no contacts or f̄0 = 0.
ForceAnisotropy force_anisotropy(const ContactList& contacts, const Anisotropy& fabric);

}  // namespace fdem
