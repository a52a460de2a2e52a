#include "core/fabric.h"

#include "synthetic_contacts.h"

#include <gtest/gtest.h>

using namespace fdem;
using fdem::testing::direction_difference;

TEST(Fabric, IsotropicSetOfFourNormalsHasNoAnisotropy) {
  ContactList contacts(4);
  const double angles[4] = {0.3, 0.3 + M_PI / 2, 0.3 + M_PI, 0.3 - M_PI / 2};
  for (int k = 0; k < 4; ++k) contacts[k].normal = {std::cos(angles[k]), std::sin(angles[k])};
  const Eigen::Matrix2d phi = fabric_tensor(contacts);
  EXPECT_NEAR(phi.trace(), 1.0, 1e-15);
  EXPECT_NEAR(fabric_anisotropy(contacts).magnitude, 0.0, 1e-15);
}

TEST(Fabric, AllNormalsAlongOneAxisGiveTheMaximumAnisotropy) {
  // φ = diag(0, 1): a_c = 2(φ1 − φ2) = 2, major direction +y = π/2 (upper end included).
  ContactList contacts(3);
  for (Contact& c : contacts) c.normal = {0.0, 1.0};
  contacts[1].normal = {0.0, -1.0};
  const Anisotropy a = fabric_anisotropy(contacts);
  EXPECT_DOUBLE_EQ(a.magnitude, 2.0);
  EXPECT_DOUBLE_EQ(a.direction, M_PI / 2);
}

TEST(Fabric, DirectionStaysInHalfOpenInterval) {
  for (double th : {-M_PI / 2, -1.0, 0.0, 1.0, M_PI / 2, 2.0}) {
    Eigen::Matrix2d m;
    m << std::cos(2 * th), std::sin(2 * th), std::sin(2 * th), -std::cos(2 * th);
    const Anisotropy a = anisotropy_of(m, 1.0);
    EXPECT_GT(a.direction, -M_PI / 2) << th;
    EXPECT_LE(a.direction, M_PI / 2) << th;
    EXPECT_NEAR(direction_difference(a.direction, th), 0.0, 1e-12) << th;
    EXPECT_NEAR(a.magnitude, 1.0, 1e-12);
  }
}

TEST(Fabric, RelativeContactDensityIsTheFittedDistribution) {
  ContactList contacts(2);
  contacts[0].normal = {1, 0};
  contacts[1].normal = {std::cos(1.0), std::sin(1.0)};
  const Anisotropy a = fabric_anisotropy(contacts);
  for (double th = -3; th < 3; th += 0.5)
    EXPECT_NEAR(relative_contact_density(a, {std::cos(th), std::sin(th)}),
                1 + a.magnitude * std::cos(2 * (th - a.direction)), 1e-12);
}

class FabricRecovery : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(FabricRecovery, RecoversDrawnAnisotropyWithin001) {
  fdem::testing::SecondOrderLaw law;
  law.a_c = GetParam().first;
  law.theta_c = GetParam().second;
  const ContactList contacts = fdem::testing::draw_contacts(law, 400000, 11);
  const Anisotropy a = fabric_anisotropy(contacts);
  EXPECT_NEAR(a.magnitude, law.a_c, 0.01);
  EXPECT_NEAR(direction_difference(a.direction, law.theta_c), 0.0, 0.01 / law.a_c);
}

INSTANTIATE_TEST_SUITE_P(Laws, FabricRecovery,
                         ::testing::Values(std::make_pair(0.3, 1.2),
                                           std::make_pair(0.5, -0.4),
                                           std::make_pair(0.2, 1.55)));
