#include "core/blocking_moment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fdem;

namespace {

// A contact between discs p and q of radii rp, rq with centres xp, xq (overlap allowed),
// pushing them apart with normal force fn and tangential force ft.
Contact disc_contact(std::int64_t p, std::int64_t q, Eigen::Vector2d xp, Eigen::Vector2d xq,
                     double rp, double fn, double ft) {
  Contact c;
  c.body_p = p;
  c.body_q = q;
  c.branch = xq - xp;
  c.normal = c.branch.normalized();
  c.contact_point = rp * c.normal;
  c.force = fn * c.normal + ft * Eigen::Vector2d(-c.normal.y(), c.normal.x());
  return c;
}

}  // namespace

TEST(BlockingMoment, DiscsGiveExactlyZero) {
  // Equal discs of radius 2^-7 m in exact contact: r = ±R n is an exact multiple of n,
  // so every moment r × n vanishes exactly, tangential forces notwithstanding.
  const double r = std::ldexp(1.0, -7);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), force(1.0, 100.0);
  ContactList contacts;
  for (int k = 0; k < 200; ++k) {
    const double th = angle(rng);
    Contact c;
    c.body_p = k % 7;
    c.body_q = 7 + (k * 3) % 5;
    c.normal = {std::cos(th), std::sin(th)};
    c.branch = 2.0 * r * c.normal;
    c.contact_point = r * c.normal;
    c.force = force(rng) * c.normal + force(rng) * Eigen::Vector2d(-c.normal.y(), c.normal.x());
    contacts.push_back(c);
  }
  const BlockingMoment bm = blocking_moment(contacts, BodyIndex({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}));
  EXPECT_EQ(bm.n_bodies_used, 12u);
  EXPECT_EQ(bm.m_b, 0.0);
  EXPECT_EQ(bm.m_b_bounded, 0.0);
}

TEST(BlockingMoment, OverlappingDiscsOfAnyRadiusGiveZeroToRoundOff) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> pos(0.0, 0.1), rad(0.006, 0.007), force(1.0, 100.0);
  ContactList contacts;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector2d xp(pos(rng), pos(rng)), xq(pos(rng), pos(rng));
    contacts.push_back(disc_contact(k % 10, 10 + k % 13, xp, xq, rad(rng), force(rng), force(rng)));
  }
  std::vector<std::int64_t> ids(23);
  for (int i = 0; i < 23; ++i) ids[i] = i;
  const BlockingMoment bm = blocking_moment(contacts, BodyIndex(ids));
  EXPECT_EQ(bm.n_bodies_used, 23u);
  EXPECT_LT(bm.m_b, 1e-13);
  EXPECT_LT(bm.m_b_bounded, 1e-13);
}

TEST(BlockingMoment, OffsetPairOfForcesHasAnalyticValue) {
  // Grain 0 at the origin squeezed between grains 1 (right) and 2 (left) by horizontal
  // normal forces F acting at (a, e) and (−a, −e): a couple 2eF against a load 2aF.
  const double a = 0.005, e = 0.0013, F = 250.0;
  Contact right;  // p = 0, q = 1, normal +x
  right.body_p = 0;
  right.body_q = 1;
  right.normal = {1, 0};
  right.branch = {0.011, 0.0};
  right.contact_point = {a, e};
  right.force = {F, 3.0};  // a tangential part must not enter M_b
  Contact left;  // p = 2, q = 0, normal +x (from 2 towards 0)
  left.body_p = 2;
  left.body_q = 0;
  left.normal = {1, 0};
  left.branch = {0.012, 0.001};
  left.contact_point = left.branch + Eigen::Vector2d(-a, -e);  // relative to grain 2
  left.force = {F, -7.0};
  const BlockingMoment bm = blocking_moment({right, left}, BodyIndex({0, 1, 2}));
  EXPECT_EQ(bm.n_bodies_used, 1u);  // grains 1 and 2 have one contact each
  EXPECT_NEAR(bm.b[0], e / a, 1e-12);
  EXPECT_NEAR(bm.b_bounded[0], e / std::hypot(a, e), 1e-12);
  EXPECT_NEAR(bm.m_b, e / a, 1e-12);
  EXPECT_TRUE(std::isnan(bm.b[1]));
  EXPECT_TRUE(std::isnan(bm.b_bounded[2]));
}

TEST(BlockingMoment, CentredLoadOnIrregularGrainHasNoMoment) {
  // Lever arms along the force lines give no moment whatever the grain's shape.
  Contact c1, c2;
  c1.body_p = 5; c1.body_q = 6; c1.normal = {0, 1};
  c1.contact_point = {0.0, 0.004}; c1.branch = {0.001, 0.01}; c1.force = {0, 10};
  c2.body_p = 4; c2.body_q = 5; c2.normal = {0, 1};
  c2.branch = {0, 0.008}; c2.contact_point = c2.branch + Eigen::Vector2d(0, -0.0065);
  c2.force = {0, 10};
  const BlockingMoment bm = blocking_moment({c1, c2}, BodyIndex({4, 5, 6}));
  EXPECT_EQ(bm.n_bodies_used, 1u);
  EXPECT_EQ(bm.m_b, 0.0);
}

TEST(BlockingMoment, UnknownBodyIsAnError) {
  Contact c;
  c.body_p = 1;
  c.body_q = 99;
  EXPECT_THROW(blocking_moment({c}, BodyIndex({1, 2})), std::out_of_range);
}
