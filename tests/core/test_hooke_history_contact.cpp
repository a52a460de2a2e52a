// The contact law of the lean loop (core/hooke_history_contact.h) against answers worked
// out by hand. Sphere j sits at +x from sphere i, one length unit away (r = 1, so that the
// unit normal is exactly (−1, 0, 0)); the radii 0.75 and 0.375 give the overlap δ = 0.125
// and the contact radii 0.6875 and 0.3125. Every number is a short binary fraction, so
// the answers are exact.
#include "core/hooke_history_contact.h"

#include <gtest/gtest.h>

using namespace fdem;

namespace {

constexpr double kRi = 0.75, kRj = 0.375, kDelta = 0.125;
constexpr double kCri = kRi - 0.5 * kDelta, kCrj = kRj - 0.5 * kDelta;
constexpr double kDt = 0.0625;
const HookeHistoryCoefficients kCoeff{1024.0, 256.0, 8.0, 4.0, 0.5};
const double kDel[3] = {-1.0, 0.0, 0.0};  // x_i − x_j
const double kRest[3] = {0.0, 0.0, 0.0};

// The pair at rest unless velocities are given.
struct Pair {
  double vi[3] = {0.0, 0.0, 0.0}, vj[3] = {0.0, 0.0, 0.0};
  double wi[3] = {0.0, 0.0, 0.0}, wj[3] = {0.0, 0.0, 0.0};
  double meff = 2.0;
  HookeHistoryPair view() const { return {kDel, 1.0, kRi, kRj, vi, vj, wi, wj, meff}; }
};

HookeHistoryForces contact(const Pair& p, double* shear, bool update = true) {
  return hooke_history_contact(p.view(), kCoeff, kDt, update, shear);
}

void expect_vector(const double* got, double x, double y, double z) {
  EXPECT_EQ(got[0], x);
  EXPECT_EQ(got[1], y);
  EXPECT_EQ(got[2], z);
}

}  // namespace

TEST(HookeHistoryContact, SpheresAtZeroOverlapDoNotTouch) {
  EXPECT_FALSE(spheres_touch(1.0, 1.0));
  EXPECT_FALSE(spheres_touch(1.0 + 1e-12, 1.0));
  EXPECT_TRUE(spheres_touch(1.0 - 1e-12, 1.0));
  EXPECT_TRUE(spheres_touch(1.0, kRi + kRj));
}

TEST(HookeHistoryContact, AtZeroOverlapAtRestThereIsNoForce) {
  const double del[3] = {-(kRi + kRj), 0.0, 0.0};
  const HookeHistoryPair p{del, (kRi + kRj) * (kRi + kRj), kRi, kRj, kRest, kRest, kRest,
                           kRest, 2.0};
  double shear[3] = {0.0, 0.0, 0.0};
  const HookeHistoryForces f = hooke_history_contact(p, kCoeff, kDt, true, shear);
  for (const double* v : {f.fi, f.fj, f.ti, f.tj}) expect_vector(v, 0.0, 0.0, 0.0);
  expect_vector(shear, 0.0, 0.0, 0.0);
}

TEST(HookeHistoryContact, NormalForceOfAnOverlapIsTheSpringPushingTheSpheresApart) {
  double shear[3] = {0.0, 0.0, 0.0};
  const HookeHistoryForces f = contact(Pair{}, shear);
  // F_n = k_n δ = 128, along the normal from j to i (−x) on i, the opposite on j.
  expect_vector(f.fi, -kCoeff.kn * kDelta, 0.0, 0.0);
  expect_vector(f.fj, kCoeff.kn * kDelta, 0.0, 0.0);
  expect_vector(f.ti, 0.0, 0.0, 0.0);
  expect_vector(f.tj, 0.0, 0.0, 0.0);
}

TEST(HookeHistoryContact, DampingOpposesTheNormalVelocityWithTheEffectiveMass) {
  Pair p;
  p.vi[0] = 0.5;  // i approaches j: v_n = −0.5
  double shear[3] = {0.0, 0.0, 0.0};
  const HookeHistoryForces f = contact(p, shear);
  // F_n = k_n δ − m_eff γ_n v_n = 128 + 2·8·0.5 = 136.
  const double fn = kCoeff.kn * kDelta + p.meff * kCoeff.gamman * 0.5;
  expect_vector(f.fi, -fn, 0.0, 0.0);
  expect_vector(f.fj, fn, 0.0, 0.0);
  expect_vector(shear, 0.0, 0.0, 0.0);  // no tangential motion

  p.vi[0] = -0.5;  // i recedes: the dashpot pulls
  EXPECT_EQ(contact(p, shear).fi[0], -(kCoeff.kn * kDelta - p.meff * kCoeff.gamman * 0.5));
}

TEST(HookeHistoryContact, SlidingGrowsTheHistorySpringByTheTangentialVelocityTimesDt) {
  Pair p;
  p.vi[1] = 0.25;  // i slides along +y past j
  double shear[3] = {0.0, 0.0, 0.0};
  const HookeHistoryForces f = contact(p, shear);
  expect_vector(shear, 0.0, 0.25 * kDt, 0.0);
  // Below the Coulomb limit (|F_t| = 4 + 2 ≤ μ F_n = 64): spring and dashpot, against
  // the slip on i, with it on j.
  const double ft = -(kCoeff.kt * 0.25 * kDt) - p.meff * kCoeff.gammat * 0.25;
  expect_vector(f.fi, -kCoeff.kn * kDelta, ft, 0.0);
  expect_vector(f.fj, kCoeff.kn * kDelta, -ft, 0.0);
  // The force at the contact point, kCri from i's centre along +x and kCrj from j's
  // along −x, turns both spheres the same way.
  expect_vector(f.ti, 0.0, 0.0, kCri * ft);
  expect_vector(f.tj, 0.0, 0.0, kCrj * ft);

  // The next step adds to it; without the update the spring is only read.
  contact(p, shear);
  expect_vector(shear, 0.0, 2 * 0.25 * kDt, 0.0);
  const HookeHistoryForces read = contact(p, shear, false);
  expect_vector(shear, 0.0, 2 * 0.25 * kDt, 0.0);
  EXPECT_EQ(read.fi[1], -(kCoeff.kt * 2 * 0.25 * kDt) - p.meff * kCoeff.gammat * 0.25);
}

TEST(HookeHistoryContact, HistoryIsProjectedOnTheContactPlane) {
  double shear[3] = {0.5, 0.0625, -0.125};  // a component along the normal (x)
  contact(Pair{}, shear);
  expect_vector(shear, 0.0, 0.0625, -0.125);
}

TEST(HookeHistoryContact, CoulombLimitTruncatesTheForceAndShortensTheHistory) {
  // k_t ξ = 256·1 = 256 > μ F_n = 0.5·128 = 64: the force is the limit, along the spring,
  // and the spring is shortened to it (ξ = 64/256), with no dashpot.
  Pair p;
  p.vi[2] = 1.0;  // a sliding velocity the truncated force ignores
  double shear[3] = {0.0, 0.0, 1.0 - 1.0 * kDt};
  const HookeHistoryForces f = contact(p, shear);
  const double limit = kCoeff.mu * kCoeff.kn * kDelta;
  expect_vector(f.fi, -kCoeff.kn * kDelta, 0.0, -limit);
  expect_vector(shear, 0.0, 0.0, limit / kCoeff.kt);
  // Torques of a force along −z at +x on i (and +z at −x on j): both about +y.
  expect_vector(f.ti, 0.0, kCri * limit, 0.0);
  expect_vector(f.tj, 0.0, kCrj * limit, 0.0);

  // Without the update the force is truncated the same, the history kept.
  double kept[3] = {0.0, 0.0, 1.0};
  EXPECT_EQ(contact(p, kept, false).fi[2], -limit);
  expect_vector(kept, 0.0, 0.0, 1.0);
}

TEST(HookeHistoryContact, RollingWithoutSlipStretchesNoSpringWhateverTheArms) {
  // i spins at Ω about z: its contact point (kCri along +x) moves with kCri Ω along +y.
  // Translating i by −kCri Ω cancels it, as does j spinning the other way with the same
  // surface speed (the arms 0.6875 and 0.3125 are 11/16 and 5/16: Ω_i = 5/8, Ω_j = −11/8).
  Pair p;
  p.wi[2] = 2.0;
  p.vi[1] = -kCri * 2.0;
  double shear[3] = {0.0, 0.0, 0.0};
  contact(p, shear);
  expect_vector(shear, 0.0, 0.0, 0.0);

  Pair q;
  q.wi[2] = 2.0 * kCrj;
  q.wj[2] = -2.0 * kCri;
  contact(q, shear);
  expect_vector(shear, 0.0, 0.0, 0.0);

  // Both spinning the same way (meshing gears): the surfaces slip by (kCri + kCrj) Ω.
  Pair gears;
  gears.wi[2] = gears.wj[2] = 2.0;
  contact(gears, shear);
  expect_vector(shear, 0.0, (kCri + kCrj) * 2.0 * kDt, 0.0);
}
