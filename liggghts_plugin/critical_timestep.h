#pragma once
// LIGGGHTS-free critical time step of a rigid clump on linear springs (compute
// fdem/dtcrit). A body of mass m and rotational inertia I whose contacts have normal
// stiffness k_n at lever arms r_c oscillates with ω_t = sqrt(Σ k_n / m) in translation and
// ω_r = sqrt(Σ k_n r_c² / I) in rotation (the tangential springs are softer, k_t < k_n,
// so using k_n is conservative). Velocity Verlet is stable for dt < 2/ω.
#include <vector>

namespace fdem {

struct ClumpContacts {
  double mass = 0.0;
  double inertia = 0.0;
  std::vector<double> lever_arms;  // |r_c|: contact point to centroid, one per contact
};

// Critical step of one body, counting at least `min_contacts` contacts: when it has
// fewer (e.g. a loose packing before consolidation), the missing ones are assumed at the
// radius sqrt(2 I / m) of the disc with the same m and I. Returns +inf without contacts
// and min_contacts == 0.
double clump_critical_timestep(const ClumpContacts& body, double kn, int min_contacts);

}  // namespace fdem
