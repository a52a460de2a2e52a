#include "core/love_weber_stress.h"

#include <cmath>
#include <stdexcept>

namespace fdem {

Eigen::Matrix2d love_weber_stress(const ContactList& contacts, double area, double thickness) {
  if (!(area > 0.0) || !(thickness > 0.0))
    throw std::invalid_argument("love_weber_stress: area and thickness must be > 0");
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  // f is the force on q from p and l points from p to q: a compressive contact has
  // f·l > 0, so the sum is compression positive.
  for (const Contact& c : contacts) s += c.force * c.branch.transpose();
  return s / (area * thickness);
}

StressInvariants stress_invariants(const Eigen::Matrix2d& sigma) {
  const Eigen::Matrix2d c = 0.5 * (sigma + sigma.transpose());
  const double mean = 0.5 * (c(0, 0) + c(1, 1));
  const double half_diff = 0.5 * (c(0, 0) - c(1, 1));
  return {mean, std::sqrt(half_diff * half_diff + c(0, 1) * c(0, 1))};
}

}  // namespace fdem
