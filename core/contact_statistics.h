#pragma once
// Counting statistics of the contact network (paper §3.3: irregular grains touch their
// neighbours at several points). Every sphere–sphere contact counts as one contact.
#include "core/body_index.h"
#include "core/contact.h"
#include <cstddef>
#include <vector>

namespace fdem {

struct ContactStatistics {
  std::size_t n_contacts = 0;  // N_c
  std::size_t n_bodies = 0;    // N_p, all bodies of the sample
  double coordination = 0.0;   // Z = 2 N_c / N_p
  // Rattlers: bodies touching fewer than two distinct neighbours, removed repeatedly
  // (removing one may leave a neighbour with a single neighbour) — they carry no load
  // in static equilibrium. Z_m = 2 N_c' / N_p' over the remaining bodies and contacts.
  std::size_t n_rattlers = 0;
  double mechanical_coordination = 0.0;
  // Distinct touching body pairs, and those touching at two or more points.
  std::size_t n_pairs = 0;
  std::size_t n_multi_contact_pairs = 0;
  double multi_contact_pair_fraction = 0.0;  // n_multi_contact_pairs / n_pairs (0 if none)
  std::vector<int> contacts_per_body;        // by BodyIndex slot
};

// Throws if a contact joins a body to itself or names a body not in `bodies`.
ContactStatistics contact_statistics(const ContactList& contacts, const BodyIndex& bodies);

}  // namespace fdem
