#include "core/contact_statistics.h"

#include <gtest/gtest.h>

using namespace fdem;

namespace {
Contact between(std::int64_t p, std::int64_t q) {
  Contact c;
  c.body_p = p;
  c.body_q = q;
  return c;
}
}  // namespace

TEST(ContactStatistics, HandBuiltNetwork) {
  // Triangle 10-11-12 (10 and 11 touch twice), 13 hangs on 10, 14 is isolated, and the
  // chain 15-16-12 peels off in two rounds: 15 first, then 16. Rattlers 13..16.
  const ContactList contacts = {between(10, 11), between(11, 10), between(11, 12),
                                between(12, 10), between(13, 10), between(15, 16),
                                between(16, 12)};
  const BodyIndex bodies({16, 15, 14, 13, 12, 11, 10});
  const ContactStatistics s = contact_statistics(contacts, bodies);
  EXPECT_EQ(s.n_contacts, 7u);
  EXPECT_EQ(s.n_bodies, 7u);
  EXPECT_DOUBLE_EQ(s.coordination, 2.0);
  EXPECT_EQ(s.n_rattlers, 4u);
  EXPECT_DOUBLE_EQ(s.mechanical_coordination, 8.0 / 3.0);
  EXPECT_EQ(s.n_pairs, 6u);
  EXPECT_EQ(s.n_multi_contact_pairs, 1u);
  EXPECT_DOUBLE_EQ(s.multi_contact_pair_fraction, 1.0 / 6.0);
  EXPECT_EQ(s.contacts_per_body[bodies.index_of(10)], 4);
  EXPECT_EQ(s.contacts_per_body[bodies.index_of(14)], 0);
}

TEST(ContactStatistics, SelfContactIsAnError) {
  EXPECT_THROW(contact_statistics({between(3, 3)}, BodyIndex({3})), std::invalid_argument);
}

TEST(ContactStatistics, DuplicateBodyIdIsAnError) {
  EXPECT_THROW(BodyIndex({1, 2, 1}), std::invalid_argument);
}

TEST(ContactStatistics, EmptyNetwork) {
  const ContactStatistics s = contact_statistics({}, BodyIndex({0, 1}));
  EXPECT_EQ(s.n_rattlers, 2u);
  EXPECT_EQ(s.coordination, 0.0);
  EXPECT_EQ(s.mechanical_coordination, 0.0);
  EXPECT_EQ(s.multi_contact_pair_fraction, 0.0);
}
