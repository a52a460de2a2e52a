#include "core/fabric.h"

#include <cmath>

namespace fdem {

Eigen::Matrix2d symmetric_deviator(const Eigen::Matrix2d& m) {
  const Eigen::Matrix2d s = 0.5 * (m + m.transpose());
  return s - 0.5 * s.trace() * Eigen::Matrix2d::Identity();
}

Anisotropy anisotropy_of(const Eigen::Matrix2d& m, double scale) {
  Anisotropy a;
  a.tensor = scale * symmetric_deviator(m);
  // A traceless symmetric 2x2 tensor is [[d, s], [s, −d]] = a [[cos 2θ, sin 2θ],
  // [sin 2θ, −cos 2θ]]: magnitude and direction follow without an eigen-solver.
  const double d = a.tensor(0, 0);
  const double s = a.tensor(0, 1);
  a.magnitude = std::hypot(d, s);
  if (a.magnitude > 0.0) {
    a.direction = 0.5 * std::atan2(s, d);
    if (a.direction <= -0.5 * M_PI) a.direction += M_PI;  // atan2 may return −π
  }
  return a;
}

Eigen::Matrix2d fabric_tensor(const ContactList& contacts) {
  Eigen::Matrix2d phi = Eigen::Matrix2d::Zero();
  if (contacts.empty()) return phi;
  for (const Contact& c : contacts) phi += c.normal * c.normal.transpose();
  return phi / static_cast<double>(contacts.size());
}

Anisotropy fabric_anisotropy(const ContactList& contacts) {
  return anisotropy_of(fabric_tensor(contacts), 4.0);
}

double relative_contact_density(const Anisotropy& fabric, const Eigen::Vector2d& n) {
  return 1.0 + n.dot(fabric.tensor * n);
}

}  // namespace fdem
