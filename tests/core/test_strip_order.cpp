#include "core/strip_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

// Points in a 1 × 1 box at random: the order is a permutation, the strips ascend, and x
// ascends within a strip.
TEST(StripOrder, SweepsStripsInYAndEachStripInX) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector2d> p(500);
  for (Eigen::Vector2d& q : p) q = {u(rng), u(rng)};
  const double strip = 0.1;
  const std::vector<int> order = fdem::strip_order(p, 0.0, strip);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int k = 0; k < 500; ++k) ASSERT_EQ(sorted[k], k);
  for (std::size_t k = 1; k < order.size(); ++k) {
    const Eigen::Vector2d &a = p[order[k - 1]], &b = p[order[k]];
    const double sa = std::floor(a.y() / strip), sb = std::floor(b.y() / strip);
    ASSERT_LE(sa, sb) << "at " << k;
    if (sa == sb) ASSERT_LT(a.x(), b.x()) << "at " << k;
  }
}

// A point on a strip's lower edge belongs to that strip; equal points keep index order.
TEST(StripOrder, EdgesAndTiesAreDecidedAlike) {
  const std::vector<Eigen::Vector2d> p = {{0.9, 0.1}, {0.1, 0.9}, {0.5, 0.5}, {0.5, 0.5}};
  // Strips of 0.5 from 0: (0.5, 0.5) lies on the lower edge of the second strip.
  EXPECT_EQ(fdem::strip_order(p, 0.0, 0.5), (std::vector<int>{0, 1, 2, 3}));
  // From 0.001 it lies in the first strip, left of (0.9, 0.1).
  EXPECT_EQ(fdem::strip_order(p, 0.001, 0.5), (std::vector<int>{2, 3, 0, 1}));
  // One strip: along x only.
  EXPECT_EQ(fdem::strip_order(p, 0.0, 1.0), (std::vector<int>{1, 2, 3, 0}));
}

}  // namespace
