#include "core/force_anisotropy.h"

#include "synthetic_contacts.h"

#include <gtest/gtest.h>

using namespace fdem;
using fdem::testing::direction_difference;
using fdem::testing::SecondOrderLaw;

namespace {

void expect_recovered(const SecondOrderLaw& law, double expected_theta_t) {
  const ContactList contacts = fdem::testing::draw_contacts(law, 400000, 5);
  const Anisotropy fabric = fabric_anisotropy(contacts);
  const ForceAnisotropy f = force_anisotropy(contacts, fabric);
  // The normal forces scatter about f̄^n(θ) with mean factor 1, so f̄0 is recovered.
  EXPECT_NEAR(f.f0 / law.f0, 1.0, 0.01);
  EXPECT_NEAR(f.normal.magnitude, law.a_n, 0.01);
  EXPECT_NEAR(f.tangential.magnitude, law.a_t, 0.01);
  EXPECT_NEAR(direction_difference(f.normal.direction, law.theta_n), 0.0, 0.01 / law.a_n);
  EXPECT_NEAR(direction_difference(f.tangential.direction, expected_theta_t), 0.0,
              0.01 / law.a_t);
}

}  // namespace

TEST(ForceAnisotropy, RecoversLawWithDocumentedTangentConvention) {
  // f̄^t = −f̄0 a_t sin 2(θ − θ_t) with t counter-clockwise (force_anisotropy.h).
  SecondOrderLaw law{0.3, 1.2, 0.5, 1.0, 0.25, 0.8, 350.0, -1.0};
  expect_recovered(law, law.theta_t);
}

TEST(ForceAnisotropy, StrongFabricDoesNotLeakIntoForceAnisotropy) {
  // Dividing by the contact density is what removes a_c from a_n: with a_n = 0 and
  // a strong fabric the estimator must still find (almost) no normal force anisotropy.
  SecondOrderLaw law{0.6, 0.3, 0.0, 0.0, 0.15, -1.3, 10.0, -1.0};
  const ContactList contacts = fdem::testing::draw_contacts(law, 400000, 9);
  const ForceAnisotropy f = force_anisotropy(contacts, fabric_anisotropy(contacts));
  EXPECT_LT(f.normal.magnitude, 0.01);
  EXPECT_NEAR(f.tangential.magnitude, law.a_t, 0.01);
  EXPECT_NEAR(direction_difference(f.tangential.direction, law.theta_t), 0.0, 0.01 / law.a_t);
}

TEST(ForceAnisotropy, PaperPlusSignIsTheClockwiseTangent) {
  // The paper writes f̄^t = +f̄0 a_t sin 2(θ − θ_t) (docs/method.md §10). Taken with the counter-clockwise
  // t, the same forces have their a^t direction turned by π/2; taken with the clockwise
  // tangent (−t), it is the documented convention. The magnitude a_t is the same.
  SecondOrderLaw law{0.2, -0.5, 0.4, -0.3, 0.3, 0.6, 1.0, +1.0};
  expect_recovered(law, law.theta_t + M_PI / 2);
}

TEST(ForceAnisotropy, CoaxialAnisotropiesOfDiscsReproduceStressRatio) {
  // For discs of one radius, σ_ij ∝ Σ f_i n_j, and the second-order theory gives
  // q/p = ½(a_c + a_n + a_t) to first order when all directions coincide: here the
  // tangential convention is what makes the three terms add.
  SecondOrderLaw law{0.2, 1.4, 0.3, 1.4, 0.1, 1.4, 1.0, -1.0};
  const ContactList contacts = fdem::testing::draw_contacts(law, 400000, 3);
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  for (const Contact& c : contacts) s += c.force * c.normal.transpose();
  const Eigen::Matrix2d sym = 0.5 * (s + s.transpose());
  const double p = 0.5 * sym.trace();
  const double q = std::hypot(0.5 * (sym(0, 0) - sym(1, 1)), sym(0, 1));
  const ForceAnisotropy f = force_anisotropy(contacts, fabric_anisotropy(contacts));
  const double sff = 0.5 * (fabric_anisotropy(contacts).magnitude + f.normal.magnitude +
                            f.tangential.magnitude);
  // Exact theory: q/p = ½(a_c + a_n + a_t) + O(a_c a_n) cross terms.
  EXPECT_NEAR(q / p, sff, 0.5 * law.a_c * law.a_n + 0.01);
}

TEST(ForceAnisotropy, NoContactsGiveZeros) {
  const ForceAnisotropy f = force_anisotropy({}, Anisotropy{});
  EXPECT_EQ(f.f0, 0.0);
  EXPECT_EQ(f.normal.magnitude, 0.0);
  EXPECT_EQ(f.tangential.magnitude, 0.0);
}
