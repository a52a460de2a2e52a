// Hexatic bond order on contact networks with known answers.
#include "core/bond_order.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fdem;

namespace {

Contact bond(std::int64_t p, std::int64_t q, double angle) {
  Contact c;
  c.body_p = p;
  c.body_q = q;
  c.branch = Eigen::Vector2d(std::cos(angle), std::sin(angle)) * 0.013;
  c.normal = c.branch.normalized();
  return c;
}

// A periodic lattice of nx × ny bodies with the given bond directions from each body.
ContactList lattice(int nx, int ny, const std::vector<std::pair<int, int>>& offsets,
                    const std::vector<double>& angles, double rotation) {
  ContactList out;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (std::size_t k = 0; k < offsets.size(); ++k) {
        const int i2 = (i + offsets[k].first + nx) % nx, j2 = (j + offsets[k].second + ny) % ny;
        out.push_back(bond(i * ny + j, i2 * ny + j2, angles[k] + rotation));
      }
  return out;
}

const double kPi = std::acos(-1.0);

}  // namespace

TEST(BondOrder, TriangularLatticeIsOneAtAnyOrientation) {
  // Three bonds per body (the other three are the neighbours' bonds seen backwards).
  for (double rot : {0.0, 0.3, 1.1}) {
    const auto b = hexatic_bond_order(lattice(10, 10, {{1, 0}, {0, 1}, {-1, 1}}, {0, kPi / 3, 2 * kPi / 3}, rot));
    EXPECT_EQ(b.n_bodies, 100);
    EXPECT_NEAR(b.local, 1.0, 1e-12);
    EXPECT_NEAR(b.global, 1.0, 1e-12);
  }
}

TEST(BondOrder, SquareLatticeIsZero) {
  const auto b = hexatic_bond_order(lattice(10, 10, {{1, 0}, {0, 1}}, {0, kPi / 2}, 0.4));
  EXPECT_NEAR(b.local, 0.0, 1e-12);  // exp(6iφ) over 0, 90, 180, 270 degrees cancels
  EXPECT_NEAR(b.global, 0.0, 1e-12);
}

TEST(BondOrder, TwoCrystalsOfOppositePhaseAreLocallyOrderedGloballyNot) {
  // Rotated by 30 degrees, exp(6iφ) flips sign: the global order cancels, the local stays.
  ContactList a = lattice(10, 10, {{1, 0}, {0, 1}, {-1, 1}}, {0, kPi / 3, 2 * kPi / 3}, 0.0);
  ContactList b = lattice(10, 10, {{1, 0}, {0, 1}, {-1, 1}}, {0, kPi / 3, 2 * kPi / 3}, kPi / 6);
  for (auto& c : b) {
    c.body_p += 1000;
    c.body_q += 1000;
  }
  a.insert(a.end(), b.begin(), b.end());
  const auto o = hexatic_bond_order(a);
  EXPECT_NEAR(o.local, 1.0, 1e-12);
  EXPECT_NEAR(o.global, 0.0, 1e-12);
}

TEST(BondOrder, RandomBondsGiveTheRandomWalkValue) {
  // Four neighbours of random direction per body: E|ψ6_j|² = 1/4, mean |ψ6_j| ≈ 0.44
  // (Rayleigh-like), global ≈ 1/sqrt(bonds).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0, 2 * kPi);
  ContactList c;
  const int n = 4000;
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < 2; ++k) c.push_back(bond(j, (j + 1 + k * 7) % n, angle(rng)));
  const auto o = hexatic_bond_order(c);
  EXPECT_EQ(o.n_bodies, n);
  EXPECT_GT(o.local, 0.35);
  EXPECT_LT(o.local, 0.55);
  EXPECT_LT(o.global, 0.05);
}

TEST(BondOrder, MultiContactPairsCountOnceAndRattlersAreLeftOut) {
  // Body 0 touches 1 at three points and 2 once; body 3 touches only 0 (a rattler).
  ContactList c = {bond(0, 1, 0.0), bond(0, 1, 0.0), bond(0, 1, 0.0), bond(0, 2, kPi / 3), bond(3, 0, 0.2)};
  const auto o = hexatic_bond_order(c);
  EXPECT_EQ(o.n_bodies, 1);  // only body 0 has two or more neighbours (1, 2, 3: three)
  // ψ6 of body 0: bonds at 0, 60 degrees and the reverse of 0.2 rad (0.2 + π).
  const std::complex<double> psi =
      (std::polar(1.0, 0.0) + std::polar(1.0, 2 * kPi) + std::polar(1.0, 6 * (0.2 + kPi - 2 * kPi))) / 3.0;
  EXPECT_NEAR(o.local, std::abs(psi), 1e-12);
  EXPECT_TRUE(hexatic_bond_order({}).n_bodies == 0);
}
