// Exact polygon properties against analytic shapes.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>
#include <algorithm>

#include "core/polygon.h"

using namespace fdem;

namespace {
Polygon rectangle(double a, double b, Vec2 o, double angle = 0.0) {
  Polygon p{{-a / 2, -b / 2}, {a / 2, -b / 2}, {a / 2, b / 2}, {-a / 2, b / 2}};
  const Eigen::Rotation2Dd R(angle);
  for (Vec2& v : p) v = o + R * v;
  return p;
}
}  // namespace

TEST(Polygon, RectangleFarFromOrigin) {
  const double a = 3.0, b = 0.5;
  const PolygonProperties pp = polygon_properties(rectangle(a, b, {1e3, -2e3}));
  EXPECT_NEAR(pp.area, a * b, 1e-9);
  EXPECT_NEAR(pp.centroid.x(), 1e3, 1e-9);
  EXPECT_NEAR(pp.centroid.y(), -2e3, 1e-9);
  EXPECT_NEAR(pp.sxx, b * a * a * a / 12, 1e-7);
  EXPECT_NEAR(pp.syy, a * b * b * b / 12, 1e-7);
  EXPECT_NEAR(pp.sxy, 0.0, 1e-7);
  EXPECT_NEAR(pp.polar_moment_centroid, a * b * (a * a + b * b) / 12, 1e-7);
}

TEST(Polygon, RotatedRectangleProductMoment) {
  // Rotating by φ: sxy = (Iu − Iv) sin φ cos φ with Iu = ∫u², Iv = ∫v² in the body frame.
  const double a = 2.0, b = 1.0, phi = 0.3;
  const PolygonProperties pp = polygon_properties(rectangle(a, b, {0.2, 0.1}, phi));
  const double iu = b * a * a * a / 12, iv = a * b * b * b / 12;
  EXPECT_NEAR(pp.sxy, (iu - iv) * std::sin(phi) * std::cos(phi), 1e-12);
  EXPECT_NEAR(pp.sxx, iu * std::cos(phi) * std::cos(phi) + iv * std::sin(phi) * std::sin(phi), 1e-12);
}

TEST(Polygon, RightTriangleCentroid) {
  const PolygonProperties pp = polygon_properties({{0, 0}, {3, 0}, {0, 6}});
  EXPECT_NEAR(pp.area, 9.0, 1e-12);
  EXPECT_NEAR(pp.centroid.x(), 1.0, 1e-12);
  EXPECT_NEAR(pp.centroid.y(), 2.0, 1e-12);
  // Polar moment about the centroid of a right triangle with legs a, b: ab(a²+b²)/36.
  EXPECT_NEAR(pp.polar_moment_centroid, 3.0 * 6.0 * (9.0 + 36.0) / 36.0, 1e-12);
}

TEST(Polygon, FineRegularPolygonApproachesDisc) {
  const int n = 4096;
  const double r = 0.0065;
  Polygon p;
  for (int i = 0; i < n; ++i) p.emplace_back(r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n));
  const PolygonProperties pp = polygon_properties(p);
  EXPECT_NEAR(pp.area / (M_PI * r * r), 1.0, 1e-5);
  EXPECT_NEAR(pp.polar_moment_centroid / (M_PI * std::pow(r, 4) / 2), 1.0, 1e-5);
}

TEST(Polygon, PrismPropertiesAndClockwiseInput) {
  Polygon p = rectangle(2.0, 1.0, {0, 0});
  const RigidBodyProperties ccw = prism_properties(polygon_properties(p), 0.1, 2000.0);
  std::reverse(p.begin(), p.end());
  const PolygonProperties cw_pp = polygon_properties(p);
  EXPECT_LT(cw_pp.area, 0.0);
  const RigidBodyProperties cw = prism_properties(cw_pp, 0.1, 2000.0);
  const double m = 2.0 * 0.1 * 2000.0;
  EXPECT_NEAR(ccw.mass, m, 1e-9);
  EXPECT_NEAR(cw.mass, m, 1e-9);
  EXPECT_NEAR(ccw.inertia_zz, m * (4.0 + 1.0) / 12.0, 1e-9);
  EXPECT_NEAR(cw.inertia_zz, ccw.inertia_zz, 1e-12);
  // Box a × b × t: Ixx = m (b² + t²)/12, Iyy = m (a² + t²)/12.
  EXPECT_NEAR(ccw.inertia_tensor[0], m * (1.0 + 0.01) / 12.0, 1e-9);
  EXPECT_NEAR(ccw.inertia_tensor[3], m * (4.0 + 0.01) / 12.0, 1e-9);
  EXPECT_NEAR(ccw.inertia_tensor[5], ccw.inertia_zz, 1e-15);
  EXPECT_THROW(prism_properties(polygon_properties(p), 0.0, 2000.0), std::invalid_argument);
}

TEST(Polygon, Simplicity) {
  EXPECT_TRUE(polygon_is_simple(rectangle(1, 1, {0, 0})));
  EXPECT_FALSE(polygon_is_simple({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));  // bow tie
  EXPECT_THROW(polygon_properties({{0, 0}, {1, 0}}), std::invalid_argument);
}

TEST(Polygon, ContainsPointsOfARotatedRectangleAndAConcaveShape) {
  const Polygon r = rectangle(2.0, 1.0, {5, -3}, 0.4);
  EXPECT_TRUE(polygon_contains(r, {5, -3}));
  const Eigen::Rotation2Dd R(0.4);
  EXPECT_TRUE(polygon_contains(r, Vec2(5, -3) + R * Vec2(0.95, 0.45)));
  EXPECT_FALSE(polygon_contains(r, Vec2(5, -3) + R * Vec2(1.05, 0.0)));
  EXPECT_FALSE(polygon_contains(r, Vec2(5, -3) + R * Vec2(0.0, 0.55)));
  // Either orientation.
  Polygon cw = r;
  std::reverse(cw.begin(), cw.end());
  EXPECT_TRUE(polygon_contains(cw, {5, -3}));
  // An L shape: the notch is outside although it lies inside the bounding box.
  const Polygon l{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_TRUE(polygon_contains(l, {0.5, 1.5}));
  EXPECT_TRUE(polygon_contains(l, {1.5, 0.5}));
  EXPECT_FALSE(polygon_contains(l, {1.5, 1.5}));
  // A ray through a vertex counts once: (−1, 1) is level with the vertices (2, 1), (1, 1).
  EXPECT_FALSE(polygon_contains(l, {-1, 1}));
  EXPECT_TRUE(polygon_contains(l, {0.5, 1}));
  EXPECT_FALSE(polygon_contains({}, {0, 0}));
}

// Unit square: distance to the nearest edge, sign from the crossing number; a repeated
// vertex (zero-length edge) counts as a point.
TEST(Polygon, DistanceToBoundaryWithInsideFlag) {
  const fdem::Polygon square = {{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto in = fdem::polygon_distance(square, {0.25, 0.5});
  EXPECT_TRUE(in.inside);
  EXPECT_NEAR(in.distance, 0.25, 1e-15);
  EXPECT_NEAR(in.signed_inside(), 0.25, 1e-15);
  const auto out = fdem::polygon_distance(square, {2.0, 2.0});
  EXPECT_FALSE(out.inside);
  EXPECT_NEAR(out.distance, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(out.signed_inside(), -std::sqrt(2.0), 1e-15);
}
