#include "core/force_anisotropy.h"

namespace fdem {

ForceAnisotropy force_anisotropy(const ContactList& contacts, const Anisotropy& fabric) {
  ForceAnisotropy out;
  if (contacts.empty()) return out;
  Eigen::Matrix2d fn_tensor = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d ft_tensor = Eigen::Matrix2d::Zero();
  for (const Contact& c : contacts) {
    const double weight = 1.0 / relative_contact_density(fabric, c.normal);
    const double fn = c.force.dot(c.normal);
    const Eigen::Vector2d ft = c.force - fn * c.normal;
    fn_tensor += (weight * fn) * (c.normal * c.normal.transpose());
    ft_tensor += weight * (ft * c.normal.transpose());
  }
  const double n = static_cast<double>(contacts.size());
  fn_tensor /= n;
  ft_tensor /= n;
  out.f0 = fn_tensor.trace();
  if (out.f0 == 0.0) return out;
  out.normal = anisotropy_of(fn_tensor, 4.0 / out.f0);
  out.tangential = anisotropy_of(ft_tensor, 4.0 / out.f0);
  return out;
}

}  // namespace fdem
