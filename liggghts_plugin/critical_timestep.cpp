#include "liggghts_plugin/critical_timestep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fdem {

double clump_critical_timestep(const ClumpContacts& body, double kn, int min_contacts) {
  if (!(body.mass > 0.0) || !(body.inertia > 0.0) || !(kn > 0.0))
    throw std::invalid_argument("clump_critical_timestep: mass, inertia and kn must be > 0");
  const int n = static_cast<int>(body.lever_arms.size());
  const double r_ref = std::sqrt(2.0 * body.inertia / body.mass);
  double k_rot = 0.0;
  for (double r : body.lever_arms) k_rot += kn * r * r;
  const int missing = std::max(0, min_contacts - n);
  k_rot += missing * kn * r_ref * r_ref;
  const double k_trans = kn * (n + missing);
  if (k_trans <= 0.0) return std::numeric_limits<double>::infinity();
  const double dt_t = 2.0 * std::sqrt(body.mass / k_trans);
  const double dt_r = k_rot > 0.0 ? 2.0 * std::sqrt(body.inertia / k_rot)
                                  : std::numeric_limits<double>::infinity();
  return std::min(dt_t, dt_r);
}

}  // namespace fdem
