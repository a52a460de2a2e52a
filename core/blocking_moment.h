#pragma once
// Blocking moment (docs/method.md §12): how far the normal contact forces on a grain
// fail to pass through its centroid, relative to the load the grain carries.
//   b_i = |Σ_c r^c × f_n^c| / |Σ_c r^c · f_n^c|           (paper, column m_b)
//   b_i^bounded = |Σ_c r^c × f_n^c| / Σ_c |r^c| |f_n^c|    (in [0, 1], m_b_bounded)
// r^c: from the centroid of body i to the contact point; f_n^c: normal force on i.
// M_b = mean of b_i over the bodies with at least two contacts and a non-zero
// denominator. For discs every normal force passes through the centre: M_b = 0 up to
// the rounding of r × n (exactly 0 when r is an exact multiple of n).
#include "core/body_index.h"
#include "core/contact.h"
#include <cstddef>
#include <vector>

namespace fdem {

struct BlockingMoment {
  double m_b = 0.0;
  double m_b_bounded = 0.0;
  std::size_t n_bodies_used = 0;  // N_p of the mean
  // Per BodyIndex slot; NaN for the bodies left out of the mean.
  std::vector<double> b;
  std::vector<double> b_bounded;
};

BlockingMoment blocking_moment(const ContactList& contacts, const BodyIndex& bodies);

}  // namespace fdem
