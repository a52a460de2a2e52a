// A packing moved rigidly to the poses of a grain dump.
#include "core/packing_restate.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fdem;

namespace {

// Two grains at (0.1, 0.1) and (0.3, 0.1), theta 0, each with circles at ±0.01 on x.
Packing two_grains() {
  Packing p;
  p.Lx = p.Ly = 0.4;
  p.thickness = 1;
  p.density = 2650;
  for (int i = 0; i < 2; ++i) {
    PackingGrain g;
    g.id = i;
    g.x = 0.1 + 0.2 * i;
    g.y = 0.1;
    g.r0 = g.area = g.mass = g.inertia = 1;
    p.grains.push_back(g);
    p.circles.push_back({{i, g.x - 0.01, g.y, 0.01, 0}, {i, g.x + 0.01, g.y, 0.01, 0}});
    p.contours.push_back({Vec2(g.x + 0.02, g.y), Vec2(g.x, g.y + 0.02), Vec2(g.x - 0.02, g.y)});
  }
  return p;
}

GrainDump dump(std::vector<GrainRecord> grains, double lx = 0.38, double ly = 0.41) {
  GrainDump d;
  d.cell = {1000, lx, ly, 1};
  d.grains = std::move(grains);
  return d;
}

}  // namespace

TEST(PackingRestate, EachGrainMovesRigidlyIntoTheDumpedCell) {
  const double half_pi = std::acos(0.0);
  // Grain 0 (body 1) turned by 90 degrees and moved; grain 1 only moved.
  const Packing p = restate_packing(two_grains(), dump({{2, 0.25, 0.2, 0.0, 0.0}, {1, 0.05, 0.3, half_pi, 0.0}}));
  EXPECT_DOUBLE_EQ(p.Lx, 0.38);
  EXPECT_DOUBLE_EQ(p.Ly, 0.41);
  EXPECT_DOUBLE_EQ(p.grains[0].theta, half_pi);
  EXPECT_NEAR(p.circles[0][0].x, 0.05, 1e-15);  // (-0.01, 0) turned to (0, -0.01)
  EXPECT_NEAR(p.circles[0][0].y, 0.29, 1e-15);
  EXPECT_NEAR(p.circles[0][1].y, 0.31, 1e-15);
  EXPECT_NEAR(p.contours[0][0].x(), 0.05, 1e-15);  // (0.02, 0) turned to (0, 0.02)
  EXPECT_NEAR(p.contours[0][0].y(), 0.32, 1e-15);
  EXPECT_NEAR(p.circles[1][1].x, 0.26, 1e-15);
  EXPECT_NEAR(p.circles[1][1].y, 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(p.circles[1][1].r, 0.01);
  EXPECT_DOUBLE_EQ(p.grains[1].mass, 1.0);  // shapes and masses are the packing's
}

TEST(PackingRestate, RefusesADumpOfAnotherSample) {
  const auto message = [](const GrainDump& d) {
    try {
      restate_packing(two_grains(), d);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(dump({{1, 0.1, 0.1, 0, 0}})), "the dump has 1 bodies, the packing 2 grains");
  EXPECT_EQ(message(dump({{1, 0.1, 0.1, 0, 0}, {1, 0.2, 0.1, 0, 0}})),
            "dump body 1 is no grain of the packing, or appears twice");
  EXPECT_EQ(message(dump({{1, 0.1, 0.1, 0, 0}, {3, 0.2, 0.1, 0, 0}})),
            "dump body 3 is no grain of the packing, or appears twice");
  EXPECT_EQ(message(dump({{1, 0.1, 0.1, 0, 0}, {2, 0.39, 0.1, 0, 0}})),
            "dump body 2 at (0.39, 0.1) is outside the cell 0.38 x 0.41");
}
