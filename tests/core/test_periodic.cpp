// Wrapping into the periodic cell and minimum images (core/periodic.h).
#include <gtest/gtest.h>

#include <cmath>

#include "core/periodic.h"

using namespace fdem;

TEST(Periodic, WrapIntoTheCell) {
  EXPECT_DOUBLE_EQ(wrap_periodic(0.25, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(wrap_periodic(1.25, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(wrap_periodic(-0.25, 1.0), 0.75);
  EXPECT_DOUBLE_EQ(wrap_periodic(-3.75, 2.0), 0.25);
  EXPECT_EQ(wrap_periodic(0.0, 1.0), 0.0);
  EXPECT_EQ(wrap_periodic(1.0, 1.0), 0.0);
}

TEST(Periodic, WrapIsStrictlyBelowTheLength) {
  // −1e-17 + 1 rounds to exactly 1 in double precision: the result must still be < L.
  const double x = wrap_periodic(-1e-17, 1.0);
  EXPECT_GE(x, 0.0);
  EXPECT_LT(x, 1.0);
  for (double L : {0.1, 0.3, 7.0})
    for (double v : {-1e-18, -5e-17, -L * 1e-16, 3 * L - 1e-16})
      EXPECT_LT(wrap_periodic(v, L), L) << v << " in " << L;
}

TEST(Periodic, MinimumImageIsTheNearestImage) {
  EXPECT_DOUBLE_EQ(minimum_image(0.2, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(minimum_image(0.8, 1.0), -0.2);
  EXPECT_DOUBLE_EQ(minimum_image(-0.8, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(minimum_image(2.3, 2.0), 0.3);
  for (double d = -3.0; d <= 3.0; d += 0.37) {
    const double m = minimum_image(d, 1.3);
    EXPECT_LE(std::fabs(m), 0.65 + 1e-15);
    EXPECT_NEAR(std::remainder(d - m, 1.3), 0.0, 1e-12);  // differs by whole lengths
  }
}
