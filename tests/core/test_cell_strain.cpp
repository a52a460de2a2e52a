// Axial and volumetric strain of the periodic cell (core/cell_strain.h).
#include <gtest/gtest.h>

#include "core/cell_strain.h"

using namespace fdem;

TEST(CellStrain, ZeroAtTheReference) {
  const CellStrain e = cell_strain(0.3, 0.4, 0.3, 0.4);
  EXPECT_EQ(e.axial, 0.0);
  EXPECT_EQ(e.volumetric, 0.0);
}

TEST(CellStrain, CompressionIsPositive) {
  // y shortened by 10 %, x lengthened by 5 %: ε_a = 0.1, ε_v = 1 − 0.9·1.05 = 0.055.
  const CellStrain e = cell_strain(1.05, 0.9, 1.0, 1.0);
  EXPECT_NEAR(e.axial, 0.1, 1e-15);
  EXPECT_NEAR(e.volumetric, 0.055, 1e-15);
  // Dilation: the area grows, ε_v < 0.
  EXPECT_LT(cell_strain(1.2, 0.9, 1.0, 1.0).volumetric, 0.0);
}

TEST(CellStrain, OnlyTheAreaCountsForTheVolumetricStrain) {
  const CellStrain a = cell_strain(2.0, 0.5, 1.0, 1.0);
  EXPECT_NEAR(a.volumetric, 0.0, 1e-15);
  EXPECT_NEAR(a.axial, 0.5, 1e-15);
  // x does not enter ε_a.
  EXPECT_EQ(cell_strain(3.0, 0.8, 1.0, 1.0).axial, cell_strain(0.5, 0.8, 1.0, 1.0).axial);
}

TEST(CellStrain, ScaleFree) {
  const CellStrain a = cell_strain(1.1, 0.7, 1.0, 1.0), b = cell_strain(0.011, 0.007, 0.01, 0.01);
  EXPECT_NEAR(a.axial, b.axial, 1e-14);
  EXPECT_NEAR(a.volumetric, b.volumetric, 1e-14);
}
