#include "core/micromechanics.h"

#include "synthetic_contacts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace fdem;

namespace {
std::vector<BodyRotation> bodies_of(const ContactList& contacts) {
  std::vector<BodyRotation> bodies;
  for (const Contact& c : contacts)
    for (std::int64_t id : {c.body_p, c.body_q}) bodies.push_back({id, 0.001 * id});
  return bodies;
}
}  // namespace

TEST(Micromechanics, OneColumnPerValue) {
  const auto& cols = micromechanics_columns();
  EXPECT_EQ(micromechanics_values(Micromechanics{}).size(), cols.size());
  const std::vector<std::string> shear_csv = {
      "n_contacts", "coordination", "a_c", "theta_c", "a_n", "theta_n",
      "a_t", "theta_t", "sff_q_over_p", "m_b", "rotation_mobility"};
  EXPECT_TRUE(std::equal(shear_csv.begin(), shear_csv.end(), cols.begin()));
}

TEST(Micromechanics, CombinesThePartsAndIgnoresBodyOrder) {
  fdem::testing::SecondOrderLaw law{0.3, 1.2, 0.4, 1.1, 0.2, 1.0, 100.0, -1.0};
  const ContactList contacts = fdem::testing::draw_contacts(law, 2000, 8);
  std::vector<BodyRotation> bodies = bodies_of(contacts);
  const Micromechanics m = compute_micromechanics(contacts, bodies, 0.25, 1.0);
  std::reverse(bodies.begin(), bodies.end());
  const Micromechanics r = compute_micromechanics(contacts, bodies, 0.25, 1.0);
  EXPECT_EQ(micromechanics_values(m), micromechanics_values(r));

  EXPECT_EQ(m.contacts.n_contacts, 2000u);
  EXPECT_DOUBLE_EQ(m.contacts.coordination, 1.0);  // every synthetic body touches once
  EXPECT_DOUBLE_EQ(m.fabric.magnitude, fabric_anisotropy(contacts).magnitude);
  EXPECT_DOUBLE_EQ(m.sff_q_over_p, 0.5 * (m.fabric.magnitude + m.forces.normal.magnitude +
                                          m.forces.tangential.magnitude));
  EXPECT_DOUBLE_EQ(m.q_over_p, m.invariants.q / m.invariants.p);
  EXPECT_GT(m.invariants.p, 0.0);
  double sum = 0;
  for (const BodyRotation& b : bodies) sum += b.rotation * b.rotation;
  EXPECT_NEAR(m.rotation_mobility, std::sqrt(sum / bodies.size()), 1e-15);
}
