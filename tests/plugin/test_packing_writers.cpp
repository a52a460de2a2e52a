// The hand-made packing folders of the plugin and verification tests (test_packing.h)
// pass the validation that fdem/insert runs (core/packing_validation.h): dimers and
// discs without contours (not tested for overlaps, so discs may touch or overlap on
// purpose), polygons with every data file. Inconsistent values are still caught
// without contours, through the bounds the circles give.
#include "test_packing.h"

#include "../core/temp_dir.h"
#include "core/packing_validation.h"

#include <gtest/gtest.h>

#include <fstream>

namespace {

void expect_valid(const std::string& dir, bool contours) {
  const fdem::PackingCheck c = fdem::check_packing(dir);
  EXPECT_TRUE(c.problems.empty()) << dir << ":\n" << fdem::problems_text(c.problems);
  EXPECT_EQ(c.contours_checked, contours) << dir;
}

TEST(PackingWriters, TestPackingsPassTheValidationOfFdemInsert) {
  const fdem::test::TempDir tmp("writers");
  std::string d = tmp / "lattice";
  fdem::test::write_dimer_packing(d, fdem::test::DimerLattice{});
  expect_valid(d, false);

  // Centroids on the periodic boundaries and at a corner (PluginBiaxial, PluginMultisphere).
  d = tmp / "loose";
  fdem::test::DimerLattice loose;
  std::vector<fdem::test::PlacedDimer> grains;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) grains.push_back({i * 16e-3, j * 16e-3, 0.7 * (i + 3 * j)});
  fdem::test::write_dimer_packing(d, loose, 48e-3, 48e-3, grains);
  expect_valid(d, false);
  d = tmp / "corner";
  fdem::test::write_dimer_packing(d, loose, 0.1, 0.05, {{1e-4, 0.05 - 1e-3, 0.0}});
  expect_valid(d, false);

  // Discs overlapping by 1e-5 m through the boundary (verification lattices) and of
  // different radii, other thickness and density.
  d = tmp / "discs";
  fdem::test::write_disc_packing(d, 0.02, 0.01, {{0.005, 0.005, 0.005 + 5e-6}, {0.015, 0.005, 0.005 + 5e-6}}, 0.5,
                                 2000.0);
  expect_valid(d, false);

  d = tmp / "polygons";
  fdem::test::write_polygon_packing(
      d, 0.05, 0.05,
      {{fdem::test::square_outline(4e-3), {{{0, 0}, 3.9e-3}}, 0.0125, 0.025, 0.0},
       {fdem::test::square_outline(4e-3), {{{-2e-3, 0}, 1.9e-3}, {{2e-3, 0}, 1.9e-3}}, 0.0375, 0.001, 0.4}});
  expect_valid(d, true);
}

TEST(PackingWriters, WithoutContoursTheCirclesStillBoundTheInertia) {
  const fdem::test::TempDir tmp("writers");
  const std::string d = tmp / "bounds";
  fdem::test::write_disc_packing(d, 0.02, 0.02, {{0.005, 0.005, 0.004}, {0.015, 0.015, 0.004}});
  // Grain 0: half the inertia of its disc; grain 1: its circle 5 mm away from it.
  std::ofstream(d + "/grains.csv") << "id,x,y,theta,r0,area,mass,inertia\n"
                                   << "0,0.005,0.005,0,0.004,5.0265482457436692e-05,0.13320352851220723,"
                                   << 0.25 * 0.13320352851220723 * 0.004 * 0.004 << "\n"
                                   << "1,0.015,0.015,0,0.004,5.0265482457436692e-05,0.13320352851220723,"
                                   << 0.5 * 0.13320352851220723 * 0.004 * 0.004 << "\n";
  std::ofstream(d + "/circles.csv") << "id,x,y,r\n0,0.005,0.005,0.004\n1,0.020,0.015,0.004\n";
  const fdem::PackingCheck c = fdem::check_packing(d);
  const std::string all = fdem::problems_text(c.problems);
  EXPECT_NE(all.find(d + "/grains.csv:2: grain 0: inertia"), std::string::npos) << all;
  EXPECT_NE(all.find("the least polar moment of any shape of its area"), std::string::npos) << all;
  EXPECT_NE(all.find(d + "/circles.csv:3: circle of grain 1 (centre (0.02, 0.015), r = 0.004, 0.005"), std::string::npos)
      << all;
  EXPECT_NE(all.find("exceeds the grain's inertia 1.06563e-06 (grains.csv:3), so it cannot lie inside the grain"),
            std::string::npos) << all;
  // A circle larger than its grain.
  std::ofstream(d + "/circles.csv") << "id,x,y,r\n0,0.005,0.005,0.0041\n1,0.015,0.015,0.004\n";
  const std::string all2 = fdem::problems_text(fdem::check_packing(d).problems);
  EXPECT_NE(all2.find(d + "/circles.csv:2: circle of grain 0 (r = 0.0041): its area"), std::string::npos) << all2;
}

}  // namespace
