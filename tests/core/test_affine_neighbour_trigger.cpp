// The rebuild criterion of fix fdem/neighbor_trigger (core/affine_neighbour_trigger.h).
#include "core/affine_neighbour_trigger.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using Eigen::Vector3d;
using fdem::affine_trigger_distance;
using fdem::non_affine_displacement;

TEST(AffineNeighbourTrigger, AffineMotionIsNoDisplacementWhereverThePointIs) {
  const Vector3d lo(0.1, -0.2, -0.02), s(1.003, 0.996, 1.0);
  for (const Vector3d x : {Vector3d(0.1, -0.2, 0), Vector3d(5.0, 7.0, 0), Vector3d(-3.0, 0.4, 0.01)}) {
    const Vector3d mapped = lo + s.cwiseProduct(x - lo);
    EXPECT_LT(non_affine_displacement(mapped, x, lo, lo, s).norm(), 1e-15 * (1 + x.norm()));
  }
}

TEST(AffineNeighbourTrigger, OwnMotionIsMeasuredOnTopOfTheAffineOne) {
  const Vector3d lo(0, 0, 0), s(1.0, 0.99, 1.0), x(0.4, 0.8, 0), own(2e-4, -1e-4, 0);
  const Vector3d w = non_affine_displacement(s.cwiseProduct(x) + own, x, lo, lo, s);
  EXPECT_NEAR((w - own).norm(), 0.0, 1e-16);
  // LAMMPS's own measure, x_now − x_build, would be dominated by the affine part here.
  EXPECT_GT((s.cwiseProduct(x) + own - x).norm(), 30 * own.norm());
}

TEST(AffineNeighbourTrigger, UndeformedOrStretchedCellKeepsHalfTheSkin) {
  EXPECT_DOUBLE_EQ(affine_trigger_distance(1e-3, 0.02, Vector3d(1, 1, 1)), 5e-4);
  EXPECT_DOUBLE_EQ(affine_trigger_distance(1e-3, 0.02, Vector3d(1.01, 1.02, 1)), 5e-4);
}

TEST(AffineNeighbourTrigger, ShrinkingCellShortensTheTriggerByTheCutoffsShrink) {
  // 1 % shorter on y: a pair one cutoff (0.021 m) apart comes 2.1e-4 m closer.
  EXPECT_NEAR(affine_trigger_distance(1e-3, 0.021, Vector3d(1.0, 0.99, 1)), 0.5 * (1e-3 - 2.1e-4), 1e-15);
  EXPECT_LE(affine_trigger_distance(1e-3, 0.021, Vector3d(1.0, 0.9, 1)), 0.0);
}

// The guarantee itself, on random pairs: a pair outside the list at the build (farther
// than R + skin) is not in contact (closer than R) after any affine deformation plus
// displacements below the trigger distance, and the bound is tight (a pair exactly at
// R + skin along y, moved by slightly more, touches).
TEST(AffineNeighbourTrigger, NoPairOutsideTheListComesIntoContactBelowTheTrigger) {
  std::mt19937 rng(27);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double skin = 1e-3, r_max = 4.5e-3, cutoff = 2 * r_max + skin;
  int tested = 0;
  for (int k = 0; k < 200000; ++k) {
    const Vector3d s(1.0 + 0.004 * (u(rng) - 0.5), 1.0 - 0.004 * u(rng), 1.0);
    const double d = affine_trigger_distance(skin, cutoff, s);
    if (d <= 0) continue;
    const double r_i = r_max * (0.1 + 0.9 * u(rng)), r_j = r_max * (0.1 + 0.9 * u(rng));
    const double R = r_i + r_j, phi = 2 * M_PI * u(rng);
    const Vector3d dir(std::cos(phi), std::sin(phi), 0);
    const Vector3d r_build = (R + skin) * (1.0 + 0.5 * u(rng)) * dir;
    // The return type is spelled out: `auto` would return an Eigen expression that refers
    // to the lambda's own temporary vector.
    const auto wobble = [&]() -> Vector3d {
      const double a = 2 * M_PI * u(rng);
      return Vector3d(std::cos(a), std::sin(a), 0) * d * u(rng);
    };
    const Vector3d r_now = s.cwiseProduct(r_build) + wobble() - wobble();
    ASSERT_GE(r_now.norm(), R) << "pair farther than R + skin came into contact";
    ++tested;
  }
  EXPECT_GT(tested, 100000);
  const Vector3d s(1.0, 0.999, 1.0);
  const double d = affine_trigger_distance(skin, cutoff, s);
  const Vector3d r_build(0, 2 * r_max + skin, 0);
  const Vector3d r_now = s.cwiseProduct(r_build) - Vector3d(0, 2.02 * d, 0);
  EXPECT_LT(r_now.norm(), 2 * r_max) << "the trigger distance is not the tight bound";
}

}  // namespace
