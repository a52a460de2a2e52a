#include "core/micromechanics.h"

#include "core/rotation_tracking.h"

namespace fdem {

Micromechanics compute_micromechanics(const ContactList& contacts,
                                      const std::vector<BodyRotation>& bodies, double area,
                                      double thickness) {
  std::vector<std::int64_t> ids;
  ids.reserve(bodies.size());
  for (const BodyRotation& b : bodies) ids.push_back(b.id);
  const BodyIndex index(ids);

  Micromechanics m;
  m.body_ids = index.ids();
  m.body_rotation.assign(index.size(), 0.0);
  for (const BodyRotation& b : bodies) m.body_rotation[index.index_of(b.id)] = b.rotation;

  m.contacts = contact_statistics(contacts, index);
  m.fabric = fabric_anisotropy(contacts);
  m.forces = force_anisotropy(contacts, m.fabric);
  m.stress = love_weber_stress(contacts, area, thickness);
  m.invariants = stress_invariants(m.stress);
  if (m.invariants.p != 0.0) m.q_over_p = m.invariants.q / m.invariants.p;
  m.sff_q_over_p =
      0.5 * (m.fabric.magnitude + m.forces.normal.magnitude + m.forces.tangential.magnitude);
  m.blocking = blocking_moment(contacts, index);
  m.bond_order = hexatic_bond_order(contacts);
  m.rotation_mobility = rotation_mobility(m.body_rotation);
  return m;
}

const std::vector<std::string>& micromechanics_columns() {
  static const std::vector<std::string> columns = {
      "n_contacts",   "coordination", "a_c",        "theta_c",
      "a_n",          "theta_n",      "a_t",        "theta_t",
      "sff_q_over_p", "m_b",          "rotation_mobility",
      "mechanical_coordination",      "n_rattlers", "multi_contact_pair_fraction",
      "f0",           "m_b_bounded",  "p_lw",       "q_lw",
      "q_over_p_lw",  "psi6_local",   "psi6_global"};
  return columns;
}

std::vector<double> micromechanics_values(const Micromechanics& m) {
  return {static_cast<double>(m.contacts.n_contacts),
          m.contacts.coordination,
          m.fabric.magnitude,
          m.fabric.direction,
          m.forces.normal.magnitude,
          m.forces.normal.direction,
          m.forces.tangential.magnitude,
          m.forces.tangential.direction,
          m.sff_q_over_p,
          m.blocking.m_b,
          m.rotation_mobility,
          m.contacts.mechanical_coordination,
          static_cast<double>(m.contacts.n_rattlers),
          m.contacts.multi_contact_pair_fraction,
          m.forces.f0,
          m.blocking.m_b_bounded,
          m.invariants.p,
          m.invariants.q,
          m.q_over_p,
          m.bond_order.local,
          m.bond_order.global};
}

}  // namespace fdem
