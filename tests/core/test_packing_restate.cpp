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

// The dump's records on lines 3, 4, ... of grains.1000.csv, as read_grain_dump numbers them.
Packing restate(const Packing& p, const GrainDump& d) {
  std::vector<std::size_t> lines;
  for (std::size_t k = 0; k < d.grains.size(); ++k) lines.push_back(3 + k);
  return restate_packing(p, d, "grains.1000.csv", lines);
}

std::string message_of(const Packing& p, const GrainDump& d) {
  try {
    restate(p, d);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(PackingRestate, EachGrainMovesRigidlyIntoTheDumpedCell) {
  const double half_pi = std::acos(0.0);
  // Grain 0 (body 1) turned by 90 degrees and moved; grain 1 only moved.
  const Packing p = restate(two_grains(), dump({{2, 0.25, 0.2, 0.0, 0.0}, {1, 0.05, 0.3, half_pi, 0.0}}));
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
  const auto message = [](const GrainDump& d) { return message_of(two_grains(), d); };
  EXPECT_EQ(message(dump({{1, 0.1, 0.1, 0, 0}})),
            "grains.1000.csv: the dump has 1 bodies, the packing 2 grains: body 2 (grain 1) is missing");
  EXPECT_EQ(message(dump({{1, 0.1, 0.1, 0, 0}, {3, 0.2, 0.1, 0, 0}})),
            "grains.1000.csv:4: dump body 3 is no grain of the packing (bodies 1..2)");
  EXPECT_EQ(message(dump({{1, 0.1, 0.1, 0, 0}, {2, 0.39, 0.1, 0, 0}})),
            "grains.1000.csv:4: dump body 2 at (0.39, 0.1) is outside the cell 0.38 x 0.41");
}

// A body given twice said only "61 bodies, 60 grains"; the
// repeated body is named with both its lines, before the count is compared.
TEST(PackingRestate, RepeatedBodyIsNamedWithBothLines) {
  EXPECT_EQ(message_of(two_grains(), dump({{1, 0.1, 0.1, 0, 0}, {2, 0.3, 0.1, 0, 0}, {1, 0.2, 0.3, 0, 0}})),
            "grains.1000.csv:5: dump body 1 appears twice (first on line 3)");
  EXPECT_EQ(message_of(two_grains(), dump({{1, 0.1, 0.1, 0, 0}, {1, 0.2, 0.1, 0, 0}})),
            "grains.1000.csv:4: dump body 1 appears twice (first on line 3)");
}

// Every pose at one point gave a packing of grains stacked on
// each other, exit 0. Circles of two grains may overlap by contact overlaps only.
TEST(PackingRestate, GrainsPlacedOntoEachOtherAreRefusedTouchingOnesAccepted) {
  Packing p = two_grains();
  for (PackingGrain& g : p.grains) g.r0 = 0.01;  // the circles' radius
  // Both grains at one point: their circles coincide, overlapping by 2 r0.
  EXPECT_EQ(message_of(p, dump({{1, 0.2, 0.2, 0, 0}, {2, 0.2, 0.2, 0, 0}})),
            "grains.1000.csv:4: dump bodies 1 and 2 (lines 3 and 4) overlap by 0.02 m = 2 r0 of the smallest "
            "grain: deeper than grains in contact (at most 0.1 r0, 0.001 m); not a state of a run of this packing");
  // Touching with an overlap of 0.0005 m = 0.05 r0 passes, 0.0015 m = 0.15 r0 does not.
  EXPECT_NO_THROW(restate(p, dump({{1, 0.1, 0.1, 0, 0}, {2, 0.1395, 0.1, 0, 0}})));
  const std::string deep = message_of(p, dump({{1, 0.1, 0.1, 0, 0}, {2, 0.1385, 0.1, 0, 0}}));
  EXPECT_NE(deep.find("overlap by 0.0014999"), std::string::npos) << deep;
  // Across the periodic boundary too.
  const std::string wrapped = message_of(p, dump({{1, 0.005, 0.1, 0, 0}, {2, 0.375, 0.1, 0, 0}}));
  EXPECT_NE(wrapped.find("dump bodies 1 and 2"), std::string::npos) << wrapped;
  // A cell too small for the test is said, not passed.
  const std::string small = message_of(p, dump({{1, 0.01, 0.01, 0, 0}, {2, 0.02, 0.03, 0, 0}}, 0.039, 0.05));
  EXPECT_NE(small.find("cannot be tested"), std::string::npos) << small;
}
