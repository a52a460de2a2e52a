// The classic shape indices (core/shape_indices.h) against shapes whose answers are
// known in closed form: a circle, an ellipse, a square, a square with rounded corners
// and a five-pointed star. The tolerances are those of the polygons (a circle of N
// vertices is cos(π/N) of one), of the inscribed-circle search (1e-4 of the box) and, for
// roundness, of the smoothing (σ = 0.5 % of the perimeter), each stated where it is used.
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>

#include "core/convex_hull.h"
#include "core/shape_indices.h"
#include "test_shapes.h"

using namespace fdem;

namespace {

Polygon ellipse(double a, double b, int n, Vec2 centre = Vec2::Zero()) {
  Polygon p;
  for (int k = 0; k < n; ++k) p.push_back(centre + Vec2(a * std::cos(2 * M_PI * k / n), b * std::sin(2 * M_PI * k / n)));
  return p;
}

Polygon square(double side) { return {{0, 0}, {side, 0}, {side, side}, {0, side}}; }

// A square of side `side` whose corners are quarter circles of radius `rho`.
Polygon rounded_square(double side, double rho, int per_corner) {
  Polygon p;
  const double h = side / 2 - rho;
  const Vec2 centres[4] = {{h, h}, {-h, h}, {-h, -h}, {h, -h}};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k <= per_corner; ++k) {
      const double t = M_PI / 2 * (c + double(k) / per_corner);
      p.push_back(centres[c] + rho * Vec2(std::cos(t), std::sin(t)));
    }
  return p;
}

// Five tips at radius 10, five valleys at radius 4.
Polygon star() { return fdem::test::star(10.0, 4.0); }

// The corner radius of the ellipse x = a cos t, y = b sin t as wadell_roundness defines
// it, without the smoothing: its length over its turning angle where the curvature
// ab / (a² sin² t + b² cos² t)^{3/2} exceeds 1/b (the inscribed circle's), by quadrature.
double ellipse_corner_radius(double a, double b) {
  double length = 0, turn = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * (k + 0.5) / n;
    const double speed = std::sqrt(a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t));
    const double kappa = a * b / (speed * speed * speed);
    if (kappa * b <= 1.0 || std::cos(t) < 0) continue;  // one of the two equal corners
    length += speed * 2 * M_PI / n;
    turn += kappa * speed * 2 * M_PI / n;
  }
  return length / turn;
}

}  // namespace

TEST(ShapeIndices, CircleHasEveryIndexOne) {
  const int n = 720;  // a regular 720-gon: its inscribed circle is cos(π/720) = 1 − 9.5e-6 of the circumscribed
  const Polygon c = ellipse(3.0, 3.0, n, {5.0, -2.0});
  const ShapeIndices s = shape_indices(c);
  EXPECT_NEAR(s.aspect_ratio, 1.0, 1e-9);
  EXPECT_NEAR(s.feret_ratio, 1.0, 1e-4);
  EXPECT_NEAR(s.circularity, 1.0, 1e-4);
  EXPECT_NEAR(s.solidity, 1.0, 1e-12);
  EXPECT_NEAR(s.sphericity, 1.0, 2e-4);  // the search's 1e-4 of the box side, relative to the radius
  EXPECT_NEAR(s.roundness, 1.0, 0.02);
  const Circle in = largest_inscribed_circle(c), out = smallest_enclosing_circle(c);
  EXPECT_NEAR((in.c - Vec2(5.0, -2.0)).norm(), 0.0, 1e-3);
  EXPECT_NEAR(out.r, 3.0, 1e-12);
  EXPECT_NEAR((out.c - Vec2(5.0, -2.0)).norm(), 0.0, 1e-9);
}

TEST(ShapeIndices, EllipseOfAspectRatioTwo) {
  const double a = 2.0, b = 1.0;
  const Polygon e = ellipse(a, b, 720);
  const ShapeIndices s = shape_indices(e);
  EXPECT_NEAR(s.aspect_ratio, a / b, 1e-4);
  EXPECT_NEAR(s.feret_ratio, a / b, 1e-4);
  EXPECT_NEAR(s.sphericity, b / a, 2e-4);
  // Ramanujan's perimeter is within 4e-5 of the ellipse's for a/b = 2.
  const double perimeter = M_PI * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
  EXPECT_NEAR(s.circularity, 4 * M_PI * M_PI * a * b / (perimeter * perimeter), 2e-4);
  EXPECT_NEAR(s.solidity, 1.0, 1e-12);
  const FeretDiameters f = feret_diameters(e);
  EXPECT_NEAR(f.max, 2 * a, 1e-12);
  EXPECT_NEAR(f.min, 2 * b, 1e-4);
  // The two corners at the ends of the major axis; smoothing rounds them by a few %.
  const Roundness r = wadell_roundness(e);
  EXPECT_EQ(r.corners, 2);
  EXPECT_NEAR(r.inscribed_radius, b, 2e-4);
  EXPECT_NEAR(r.roundness, ellipse_corner_radius(a, b) / b, 0.03);
  EXPECT_LT(r.roundness, 1.0);
}

TEST(ShapeIndices, Square) {
  const ShapeIndices s = shape_indices(square(2.0));
  EXPECT_NEAR(s.aspect_ratio, 1.0, 1e-12);
  EXPECT_NEAR(s.feret_ratio, std::sqrt(2.0), 1e-12);  // diagonal over side
  EXPECT_NEAR(s.circularity, M_PI / 4, 1e-12);
  EXPECT_NEAR(s.solidity, 1.0, 1e-12);
  EXPECT_NEAR(s.sphericity, 1 / std::sqrt(2.0), 2e-4);
  // Sharp corners: only the smoothing gives them a radius, about 2σ = 0.08 of R_in.
  const Roundness r = wadell_roundness(square(2.0));
  EXPECT_EQ(r.corners, 4);
  EXPECT_LT(r.roundness, 0.1);
  EXPECT_NEAR(r.roundness, s.roundness, 0.0);
}

// Corners that are circles of radius ρ, flat sides between them: roundness is ρ / (side/2)
// exactly; the smoothing widens each arc by up to σ = 0.037, 10 % of ρ = 0.3 and less of
// the larger ones.
TEST(ShapeIndices, RoundedSquareRoundnessIsCornerRadiusOverHalfSide) {
  for (double rho : {0.3, 0.5, 0.7}) {
    const Roundness r = wadell_roundness(rounded_square(2.0, rho, 90));
    EXPECT_EQ(r.corners, 4) << rho;
    EXPECT_NEAR(r.inscribed_radius, 1.0, 2e-4) << rho;
    EXPECT_NEAR(r.roundness, rho, 0.1 * rho) << rho;
  }
}

TEST(ShapeIndices, StarIsConcaveWithSharpTips) {
  const ShapeIndices s = shape_indices(star());
  // Star of area 200 sin 36° in a regular pentagon of area 250 sin 72°.
  EXPECT_NEAR(s.solidity, 0.4 / std::cos(M_PI / 5), 1e-12);
  EXPECT_LT(s.solidity, 1.0);
  EXPECT_NEAR(s.aspect_ratio, 1.0, 1e-9);  // 5-fold symmetry
  EXPECT_NEAR(s.feret_ratio, 2 * std::sin(2 * M_PI / 5) / (1 + std::cos(M_PI / 5)), 1e-12);
  // The inscribed circle is centred and passes through the five valleys (radius 4: the
  // edges' nearest points to the centre are their valley ends); the tips are at 10.
  EXPECT_NEAR(s.sphericity, 0.4, 2e-4 * 20 / 10);
  const Roundness r = wadell_roundness(star());
  EXPECT_EQ(r.corners, 5);  // the tips; the concave valleys are no corners
  EXPECT_LT(r.roundness, 0.3);
}

TEST(ShapeIndices, OrientationAndPositionDoNotMatter) {
  Polygon e = ellipse(1.5, 0.6, 400, {1e3, -2e3});
  const std::vector<double> ccw = shape_index_values(shape_indices(e));
  std::reverse(e.begin(), e.end());
  const std::vector<double> cw = shape_index_values(shape_indices(e));
  ASSERT_EQ(ccw.size(), shape_index_names().size());
  for (std::size_t k = 0; k < ccw.size(); ++k) EXPECT_NEAR(cw[k], ccw[k], 1e-3) << shape_index_names()[k];
}

// A disc of radius 12 on a half-pixel grid, as a threshold traces it: its steps read as
// corners and its perimeter as too long until smoothed at a few pixels.
TEST(ShapeIndices, SmoothingTakesOutAPixelStaircase) {
  Polygon steps;
  for (const Vec2& v : ellipse(12.0, 12.0, 720)) {
    const Vec2 on_grid = (2.0 * v).array().round() / 2.0;
    if (steps.empty() || on_grid != steps.back()) steps.push_back(on_grid);
  }
  if (steps.back() == steps.front()) steps.pop_back();
  const ShapeIndices raw = shape_indices(steps), smooth = shape_indices(smoothed_outline(steps, 3.0));
  EXPECT_LT(raw.circularity, 0.97);
  EXPECT_GT(smooth.circularity, 0.995);
  EXPECT_GT(smooth.roundness, 0.95);
  EXPECT_NEAR(smooth.sphericity, 1.0, 0.02);
  // A Gaussian of σ pulls a circle of radius R in by about σ²/(2R) of its arc length:
  // under 0.4 pixel here.
  const auto radius = [](const Polygon& p) { return std::sqrt(std::abs(polygon_properties(p).area) / M_PI); };
  EXPECT_NEAR(radius(smoothed_outline(steps, 3.0)), radius(steps), 0.4);
  EXPECT_THROW(smoothed_outline(steps, 0.0), std::invalid_argument);
}

TEST(ShapeIndices, PolygonsWithNothingToMeasureAreRefused) {
  EXPECT_THROW(shape_indices({{0, 0}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(shape_indices({{0, 0}, {1, 0}, {2, 0}}), std::invalid_argument);
  EXPECT_THROW(shape_indices({{0, 0}, {1, 0}, {NAN, 1}}), std::invalid_argument);
  EXPECT_THROW(wadell_roundness(square(1.0), {4, 0.01, 3}), std::invalid_argument);
  EXPECT_THROW(largest_inscribed_circle(square(1.0), 0.0), std::invalid_argument);
}
