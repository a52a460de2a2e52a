#include "core/bond_order.h"

#include <cmath>
#include <complex>
#include <map>
#include <set>
#include <utility>

namespace fdem {

BondOrder hexatic_bond_order(const ContactList& contacts) {
  // One bond per distinct pair, seen from both ends (the branch points from p to q).
  std::map<std::int64_t, std::map<std::int64_t, Eigen::Vector2d>> bonds;
  for (const Contact& c : contacts) {
    bonds[c.body_p].emplace(c.body_q, c.branch);
    bonds[c.body_q].emplace(c.body_p, -c.branch);
  }
  BondOrder out;
  std::complex<double> total = 0.0;
  double local_sum = 0.0;
  long n_bonds = 0;
  for (const auto& [body, neighbours] : bonds) {
    if (neighbours.size() < 2) continue;
    std::complex<double> psi = 0.0;
    for (const auto& [other, b] : neighbours) psi += std::polar(1.0, 6.0 * std::atan2(b.y(), b.x()));
    total += psi;
    n_bonds += static_cast<long>(neighbours.size());
    local_sum += std::abs(psi) / static_cast<double>(neighbours.size());
    ++out.n_bodies;
  }
  if (out.n_bodies > 0) {
    out.local = local_sum / out.n_bodies;
    out.global = std::abs(total) / static_cast<double>(n_bonds);
  }
  return out;
}

}  // namespace fdem
