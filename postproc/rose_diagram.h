#pragma once
// Rose diagrams (paper §3.2): contact normals and mean contact forces binned by
// direction, next to their second-order Fourier fits from the tensorial estimators.
// Each contact is counted at θ and θ + π (n and −n describe the same contact), so the
// bins cover [−π, π) and the histogram density integrates to 1 like E(θ).
#include "core/contact.h"
#include "core/micromechanics.h"

#include <string>
#include <vector>

namespace fdem {

struct RoseBin {
  double theta_lo = 0, theta_hi = 0, theta_mid = 0;
  std::size_t n_contacts = 0;
  double density = 0;      // E(θ) histogram: count / (2 N_c Δθ)
  double density_fit = 0;  // (1/2π)[1 + a_c cos 2(θ − θ_c)]
  double mean_fn = 0;      // mean normal force in the bin (0 if empty)
  double fn_fit = 0;       // f̄0 [1 + a_n cos 2(θ − θ_n)]
  double mean_ft = 0;      // mean tangential force along t = (−sin θ, cos θ)
  double ft_fit = 0;       // −f̄0 a_t sin 2(θ − θ_t)   (force_anisotropy.h convention)
};

// `m` must be compute_micromechanics() of the same contacts. n_bins ≥ 1.
std::vector<RoseBin> rose_diagram(const ContactList& contacts, const Micromechanics& m,
                                  int n_bins);

// CSV with one row per bin; write_rose_csv writes it atomically (core/atomic_file.h).
std::string rose_csv(const std::vector<RoseBin>& bins);
void write_rose_csv(const std::string& path, const std::vector<RoseBin>& bins);

}  // namespace fdem
