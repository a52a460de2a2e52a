#pragma once
// Contact sets drawn from the second-order distributions of docs/method.md §9–10, for tests:
// normals from E(θ) = (1/2π)[1 + a_c cos 2(θ − θ_c)], normal forces scattered about
// f̄^n(θ) = f̄0 [1 + a_n cos 2(θ − θ_n)], tangential forces about
// f̄^t(θ) = tangent_sign · f̄0 a_t sin 2(θ − θ_t) along t = (−sin θ, cos θ).
#include "core/contact.h"

#include <cmath>
#include <random>

namespace fdem::testing {

struct SecondOrderLaw {
  double a_c = 0, theta_c = 0, a_n = 0, theta_n = 0, a_t = 0, theta_t = 0, f0 = 1;
  double tangent_sign = -1.0;  // −1: the documented convention of force_anisotropy.h
};

inline ContactList draw_contacts(const SecondOrderLaw& law, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), unit(0.0, 1.0),
      scatter(0.2, 1.8);
  std::normal_distribution<double> tangential_noise(0.0, 0.1 * law.f0);
  ContactList contacts;
  contacts.reserve(n);
  while (contacts.size() < n) {
    const double th = angle(rng);
    // Rejection sampling: density ∝ 1 + a_c cos 2(θ − θ_c) ≤ 1 + a_c.
    if (unit(rng) * (1.0 + law.a_c) > 1.0 + law.a_c * std::cos(2.0 * (th - law.theta_c)))
      continue;
    const Eigen::Vector2d nrm(std::cos(th), std::sin(th)), tan(-std::sin(th), std::cos(th));
    const double fn = law.f0 * (1.0 + law.a_n * std::cos(2.0 * (th - law.theta_n))) *
                      scatter(rng);
    const double ft = law.tangent_sign * law.f0 * law.a_t * std::sin(2.0 * (th - law.theta_t)) +
                      tangential_noise(rng);
    Contact c;
    c.body_p = 2 * static_cast<std::int64_t>(contacts.size());
    c.body_q = c.body_p + 1;
    c.normal = nrm;
    c.force = fn * nrm + ft * tan;
    c.branch = 0.012 * nrm;
    c.contact_point = 0.006 * nrm;
    contacts.push_back(c);
  }
  return contacts;
}

// Difference of two axial directions (defined modulo π), in (−π/2, π/2].
inline double direction_difference(double a, double b) {
  double d = std::remainder(a - b, M_PI);
  if (d <= -0.5 * M_PI) d += M_PI;
  return d;
}

}  // namespace fdem::testing
