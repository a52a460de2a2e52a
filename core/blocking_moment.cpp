#include "core/blocking_moment.h"

#include <cmath>
#include <limits>

namespace fdem {

namespace {

struct NormalForceSums {
  double moment = 0.0;  // Σ r × f_n (z component)
  double load = 0.0;    // Σ r · f_n
  double bound = 0.0;   // Σ |r| |f_n|
  int contacts = 0;

  void add(const Eigen::Vector2d& r, const Eigen::Vector2d& n, double fn) {
    // f_n = fn n, so r × f_n = fn (r × n): one rounding path for every contact.
    moment += fn * (r.x() * n.y() - r.y() * n.x());
    load += fn * r.dot(n);
    bound += std::abs(fn) * r.norm();
    ++contacts;
  }
};

}  // namespace

BlockingMoment blocking_moment(const ContactList& contacts, const BodyIndex& bodies) {
  std::vector<NormalForceSums> sums(bodies.size());
  for (const Contact& c : contacts) {
    const double fn = c.force.dot(c.normal);  // on q along +n, on p along −n
    sums[bodies.index_of(c.body_p)].add(c.contact_point, c.normal, -fn);
    sums[bodies.index_of(c.body_q)].add(c.contact_point - c.branch, c.normal, fn);
  }
  BlockingMoment out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.b.assign(bodies.size(), nan);
  out.b_bounded.assign(bodies.size(), nan);
  double total = 0.0, total_bounded = 0.0;
  for (std::size_t i = 0; i < sums.size(); ++i) {
    const NormalForceSums& s = sums[i];
    if (s.contacts < 2 || s.load == 0.0) continue;
    out.b[i] = std::abs(s.moment) / std::abs(s.load);
    out.b_bounded[i] = std::abs(s.moment) / s.bound;
    total += out.b[i];
    total_bounded += out.b_bounded[i];
    ++out.n_bodies_used;
  }
  if (out.n_bodies_used > 0) {
    out.m_b = total / static_cast<double>(out.n_bodies_used);
    out.m_b_bounded = total_bounded / static_cast<double>(out.n_bodies_used);
  }
  return out;
}

}  // namespace fdem
