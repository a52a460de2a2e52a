// The kernel of a polygon (core/polygon_kernel.h) and the descriptor's centre
// (core/fourier_analysis.h): star-shaped about some point, not only about the centroid.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "core/fourier_analysis.h"
#include "core/fourier_contour.h"
#include "core/polygon_kernel.h"

using namespace fdem;

namespace {

Polygon scaled(std::vector<Vec2> p, double s) {
  for (Vec2& v : p) v *= s;
  return p;
}

// Arms of length 10 and width 1: the kernel is the unit square at the corner, the
// centroid (2.87, 2.87) lies outside the polygon.
Polygon thin_l(double s = 1.0) { return scaled({{0, 0}, {10, 0}, {10, 1}, {1, 1}, {1, 10}, {0, 10}}, s); }

// A C: the unit-wide gap's two long edges (2: y = 1, inner side below; 4: y = 2, inner
// side above) face away from each other.
Polygon c_shape(double s = 1.0) {
  return scaled({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}}, s);
}

// Number of times the ray from x at angle t crosses the polygon's boundary.
int crossings(const Polygon& p, const Vec2& x, double t) {
  const Vec2 d(std::cos(t), std::sin(t));
  int n = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2 a = p[k] - x, e = p[(k + 1) % p.size()] - p[k];
    const double den = d.x() * (-e.y()) + e.x() * d.y();
    if (den == 0.0) continue;
    const double s = (a.x() * (-e.y()) + e.x() * a.y()) / den, u = (d.x() * a.y() - d.y() * a.x()) / den;
    n += s > 0.0 && u >= 0.0 && u < 1.0;
  }
  return n;
}

}  // namespace

TEST(PolygonKernel, SquareIsItsOwnKernelAboutItsCentre) {
  const Polygon sq{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(edge_inner_distance(sq, 0, {1.5, 0.5}), 0.5);
  EXPECT_DOUBLE_EQ(edge_inner_distance(sq, 1, {2.5, 1.0}), -0.5);
  EXPECT_DOUBLE_EQ(kernel_clearance(sq, {1.0, 0.25}), 0.25);
  const KernelCentre k = polygon_kernel_centre(sq);
  EXPECT_NEAR(k.clearance, 1.0, 1e-15);
  EXPECT_NEAR((k.point - Vec2(1, 1)).norm(), 0.0, 1e-15);
}

TEST(PolygonKernel, ThinLIsStarShapedAboutItsCornerOnly) {
  for (double s : {1.0, 1e-3, 1e5}) {  // the unit does not matter
    const Polygon l = thin_l(s);
    const Vec2 centroid = polygon_properties(l).centroid;
    EXPECT_LT(kernel_clearance(l, centroid), 0.0);
    const KernelCentre k = polygon_kernel_centre(l);
    EXPECT_NEAR(k.clearance, 0.5 * s, 1e-12 * s);
    EXPECT_NEAR((k.point - Vec2(0.5, 0.5) * s).norm(), 0.0, 1e-12 * s);
    EXPECT_GE(kernel_clearance(l, k.point), 0.5 * s * (1 - 1e-12));
  }
}

TEST(PolygonKernel, CShapeHasNoKernelAndNamesTheEdgesFacingAway) {
  const KernelCentre k = polygon_kernel_centre(c_shape());
  EXPECT_NEAR(k.clearance, -0.5, 1e-12);
  EXPECT_EQ(k.limiting_edges, (std::vector<std::size_t>{2, 4}));
  EXPECT_THROW(polygon_kernel_centre(Polygon{{0, 0}, {1, 0}}), std::invalid_argument);
  Polygon cw = c_shape();
  std::reverse(cw.begin(), cw.end());
  EXPECT_THROW(polygon_kernel_centre(cw), std::invalid_argument);
}

TEST(PolygonKernel, ZeroLengthEdgesBoundNothing) {
  const Polygon sq{{0, 0}, {2, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_THROW(edge_inner_distance(sq, 1, {1, 1}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(kernel_clearance(sq, {1, 1}), 1.0);
  const KernelCentre k = polygon_kernel_centre(sq);
  EXPECT_NEAR(k.clearance, 1.0, 1e-15);
  for (std::size_t e : k.limiting_edges) EXPECT_NE(e, 1u);
}

// A contour star-shaped about a point far from its centroid: the kernel's centre sees
// the whole contour (every ray crosses it once), so its r(θ) is the contour itself.
TEST(DescriptorCentre, CentroidWhenItSeesAllElseTheKernelsCentre) {
  SpectrumLaw law;
  law.d3 = 0.12;
  std::mt19937_64 rng(4);
  const Polygon g = grain_contour(random_grain_shape(spectrum_from_law(law), rng), 0.0065);
  EXPECT_EQ(descriptor_centre(g), polygon_properties(g).centroid);  // generated grains: unchanged
  EXPECT_EQ(analyze_contour(g).origin, polygon_properties(g).centroid);

  const Polygon l = thin_l(1e-3);
  const Vec2 c = descriptor_centre(l);
  EXPECT_NEAR((c - Vec2(0.5e-3, 0.5e-3)).norm(), 0.0, 1e-15);
  for (int i = 0; i < 360; ++i) EXPECT_EQ(crossings(l, c, 2 * M_PI * (i + 0.5) / 360), 1) << i;
  const ContourAnalysis a = analyze_contour(l);
  EXPECT_EQ(a.origin, c);
  EXPECT_GT(a.r0, 1e-3);
  // Either orientation gives the same centre.
  Polygon cw = l;
  std::reverse(cw.begin(), cw.end());
  EXPECT_EQ(descriptor_centre(cw), c);
}

TEST(DescriptorCentre, CShapeIsRefusedNamingItsEdgesInTheGivenOrder) {
  for (const bool reversed : {false, true}) {
    Polygon p = c_shape(1e-3);
    if (reversed) std::reverse(p.begin(), p.end());
    try {
      analyze_contour(p);
      FAIL() << "no exception";
    } catch (const NotStarShaped& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("not star-shaped: no interior point sees the whole contour"), std::string::npos) << what;
      // Edges 2 and 4 of either order (reversed, edge 2 is the given edge 4 run backwards),
      // named by their vertices in the given order.
      EXPECT_EQ(e.edges, (std::vector<std::size_t>{2, 4}));
      EXPECT_NE(what.find(reversed ? "edges from vertex 2 (0.003, 0.002) to vertex 3 (0.001, 0.002) and from vertex 4 "
                                     "(0.001, 0.001) to vertex 5 (0.003, 0.001)"
                                   : "edges from vertex 2 (0.003, 0.001) to vertex 3 (0.001, 0.001) and from vertex 4 "
                                     "(0.001, 0.002) to vertex 5 (0.003, 0.002)"),
                std::string::npos)
          << what;
    }
  }
}

// Two bars offset by their width, joined along [2, 3] x {1}: edge 2 (y >= 1) and edge 6
// (y <= 1) lie on one line facing opposite ways, so the kernel is the segment
// [2, 3] x {1}, without interior.
TEST(DescriptorCentre, KernelWithoutInterior) {
  const Polygon z{{0, 0}, {3, 0}, {3, 1}, {5, 1}, {5, 2}, {2, 2}, {2, 1}, {0, 1}};
  const KernelCentre k = polygon_kernel_centre(z);
  EXPECT_NEAR(k.clearance, 0.0, 1e-15);
  EXPECT_NEAR(k.point.y(), 1.0, 1e-15);
  // Equal bars: the centroid (2.5, 1) is on that segment, inside the polygon, and sees
  // every edge, two of them edge-on: r(θ) is still a function about it.
  EXPECT_EQ(descriptor_centre(z), Vec2(2.5, 1.0));
  // A taller upper bar moves the centroid off the segment, and its envelope closes the
  // corners' pockets; the program's point on the segment sees everything.
  Polygon tall = z;
  tall[4].y() = tall[5].y() = 3.0;
  const Vec2 centroid = polygon_properties(tall).centroid;
  EXPECT_GT(envelope_area(tall, centroid), 9.1);
  const Vec2 c = descriptor_centre(tall);
  EXPECT_EQ(c.y(), 1.0);
  EXPECT_GT(c.x(), 2.0);
  EXPECT_LT(c.x(), 3.0);
  EXPECT_NEAR(envelope_area(tall, c), 9.0, 1e-12);
  // The upper bar lowered by a thousandth: the kernel is a strip [2, 3] x [0.999, 1].
  Polygon open = z;
  open[2].y() = open[3].y() = 0.999;
  EXPECT_NEAR(polygon_kernel_centre(open).clearance, 0.5e-3, 1e-15);
  // Its centroid (2.5, 0.9999998) is inside the strip: the descriptor's centre.
  EXPECT_GT(kernel_clearance(open, polygon_properties(open).centroid), 1e-7);
  EXPECT_EQ(descriptor_centre(open), polygon_properties(open).centroid);
}

// The envelope r_far(θ) encloses exactly the polygon about a point of its kernel, the
// polygon and its pockets elsewhere.
TEST(EnvelopeArea, ThePolygonAboutItsKernelItsPocketsAdded) {
  const Polygon l = thin_l();
  EXPECT_NEAR(envelope_area(l, {0.5, 0.5}), 19.0, 1e-12);
  EXPECT_NEAR(envelope_area(l, {0.999, 0.999}), 19.0, 1e-12);
  // From (5, 0.5) in the lower arm, the rays between those through the corners (1, 1)
  // and (1, 10) leave the lower arm through its top y = 1, cross the open corner and
  // leave last through the upper arm: the envelope closes the triangle (1, 1), (X0, 1),
  // (1, 10), X0 = 5 − 4·0.5/9.5 where the ray through (1, 10) crosses y = 1.
  const double x0 = 5.0 - 4.0 * 0.5 / 9.5;
  EXPECT_NEAR(envelope_area(l, {5.0, 0.5}), 19.0 + 0.5 * (x0 - 1.0) * 9.0, 1e-12);
  EXPECT_EQ(envelope_area(l, {5.0, 5.0}), INFINITY);  // outside: rays miss
  // A generated grain about its centroid: its area, to round-off.
  SpectrumLaw law;
  law.d3 = 0.18;
  std::mt19937_64 rng(2);
  const Polygon g = grain_contour(random_grain_shape(spectrum_from_law(law), rng), 0.0065);
  const PolygonProperties pp = polygon_properties(g);
  EXPECT_NEAR(envelope_area(g, pp.centroid), pp.area, 1e-12 * pp.area);
}

TEST(PolygonKernel, FourThousandVerticesInWellUnderASecond) {
  Polygon p;
  for (int k = 0; k < 4000; ++k) {
    const double a = 2 * M_PI * k / 4000, r = 1 + 0.3 * std::cos(200 * a);
    p.emplace_back(3.0 + r * std::cos(a), r * std::sin(a));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const KernelCentre k = polygon_kernel_centre(p);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(k.clearance, 0.0);
  EXPECT_NEAR((k.point - Vec2(3, 0)).norm(), 0.0, 1e-9);
  EXPECT_LT(s, 1.0);
}
