// ODEC clustering and its quality measures.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/fourier_contour.h"
#include "fourier_gen/odec.h"

using namespace fdem;

namespace {
Polygon grain(double d3, std::uint64_t seed, double r0 = 1.0) {
  SpectrumLaw law;
  law.d3 = d3;
  std::mt19937_64 rng(seed);
  return grain_contour(random_grain_shape(spectrum_from_law(law), rng), r0);
}
double distance_to_contour(const Vec2& x, const Polygon& p) {
  double d = INFINITY;
  for (std::size_t j = 0; j < p.size(); ++j) {
    const Vec2 a = p[j], e = p[(j + 1) % p.size()] - a;
    const double u = std::clamp((x - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (a + u * e - x).norm());
  }
  return d;
}
// Fraction of contour points (edge midpoints) farther than R + d_min from every circle.
double uncovered_fraction(const Polygon& p, const std::vector<Circle>& cs, double band) {
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 v = 0.5 * (p[i] + p[(i + 1) % p.size()]);
    bool cov = false;
    for (const Circle& c : cs) cov = cov || (v - c.c).norm() <= c.r + band + 1e-12;
    n += !cov;
  }
  return double(n) / p.size();
}
}  // namespace

TEST(Odec, DiscGivesOneCircle) {
  const Polygon p = grain(0.0, 1, 0.0065);
  const auto cs = odec_cluster(p, 0.0065);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_LT(cs[0].c.norm(), 1e-9);
  // Tangent to an edge of the regular 128-gon: its inscribed circle, r0 cos(π/128).
  EXPECT_NEAR(cs[0].r, 0.0065 * std::cos(M_PI / 128), 1e-15);
  const OdecQuality q = odec_quality(p, 0.0065, cs);
  EXPECT_GT(q.coverage, 0.999);
  EXPECT_LT(q.hausdorff, 1e-3);
}

TEST(Odec, QualityOfKnownConfigurations) {
  const Polygon p = grain(0.0, 1, 1.0);
  // A concentric half-radius disc: coverage 1/4, nothing outside, Hausdorff 0.5.
  OdecQuality q = odec_quality(p, 1.0, {{Vec2(0, 0), 0.5}});
  EXPECT_NEAR(q.coverage, 0.25, 1e-3);
  EXPECT_NEAR(q.outside_area, 0.0, 1e-9);
  EXPECT_NEAR(q.hausdorff, 0.5, 1e-3);
  // A unit disc shifted by 0.5: union ∩ polygon is the lens of two unit discs at d = 0.5.
  const double d = 0.5, lens = 2 * std::acos(d / 2) - 0.5 * d * std::sqrt(4 - d * d);
  q = odec_quality(p, 1.0, {{Vec2(d, 0), 1.0}});
  EXPECT_NEAR(q.coverage, lens / M_PI, 2e-3);
  EXPECT_NEAR(q.outside_area, (M_PI - lens) / M_PI, 2e-3);
  EXPECT_NEAR(q.max_protrusion, 0.5, 5e-3);
  EXPECT_NEAR(q.hausdorff, 0.5, 5e-3);
}

// Four circles of radius 1/2 at (±1/2, ±1/2) in the square [−1, 1]²: tangent to its
// edges, they leave a hole at the centre whose deepest points, (±(1 − 1/√2)/2, …) on each
// circle's side facing the centre, lie 1/2 + 1/(2√2) from the nearest edge (the Hausdorff
// distance: no contour point is farther than √2/2 − 1/2 from the circles). Many arcs, so
// the suprema's pruning is exercised; shifting one circle 0.2 beyond an edge makes that
// its protrusion.
TEST(Odec, HausdorffAndProtrusionOfFourCirclesInASquare) {
  const Polygon square = {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)};
  std::vector<Circle> cs = {{Vec2(0.5, 0.5), 0.5}, {Vec2(-0.5, 0.5), 0.5}, {Vec2(-0.5, -0.5), 0.5},
                            {Vec2(0.5, -0.5), 0.5}};
  OdecQuality q = odec_quality(square, 1.0, cs);
  // Sampling 5e-3 apart underestimates a supremum by at most half that.
  EXPECT_NEAR(q.hausdorff, 0.5 + 0.5 / std::sqrt(2.0), 2.5e-3);
  EXPECT_LE(q.hausdorff, 0.5 + 0.5 / std::sqrt(2.0) + 1e-12);
  EXPECT_LT(q.max_protrusion, 1e-9);
  cs[0].c = Vec2(0.7, 0.5);
  q = odec_quality(square, 1.0, cs);
  EXPECT_NEAR(q.max_protrusion, 0.2, 1e-4);
  EXPECT_LE(q.max_protrusion, 0.2 + 1e-12);
}

TEST(Odec, CoverageMeetsPmaxAndCirclesStayInside) {
  const OdecParams def;
  for (double p_max : {0.0, 0.05, 0.2}) {
    for (std::uint64_t seed = 1; seed <= 15; ++seed) {
      const Polygon p = grain(0.18, seed);
      OdecParams op = def;
      op.p_max = p_max;
      const auto cs = odec_cluster(p, 1.0, op);
      EXPECT_LE(uncovered_fraction(p, cs, op.d_min), p_max + 1e-12) << "seed " << seed;
      // Circles are tangent to edges and limited by every vertex and edge, so they stay
      // inside up to round-off: stated tolerance 1e-9 r0.
      for (const Circle& c : cs) EXPECT_GE(distance_to_contour(c.c, p) - c.r, -1e-9) << "seed " << seed;
      EXPECT_LT(odec_quality(p, 1.0, cs).max_protrusion, 1e-9);
    }
  }
}

TEST(Odec, FinerParametersNeverCoverLess) {
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    const Polygon p = grain(0.12, seed);
    double last = 0.0;
    for (double p_max : {0.3, 0.15, 0.05, 0.0}) {  // the greedy sequence only grows
      OdecParams op;
      op.p_max = p_max;
      const double cov = odec_quality(p, 1.0, odec_cluster(p, 1.0, op)).coverage;
      EXPECT_GE(cov, last - 1e-12) << "seed " << seed << " p_max " << p_max;
      last = cov;
    }
    last = 0.0;
    for (double r_min : {0.4, 0.2, 0.1, 0.05}) {
      OdecParams op;
      op.r_min = r_min;
      const double cov = odec_quality(p, 1.0, odec_cluster(p, 1.0, op)).coverage;
      EXPECT_GE(cov, last - 1e-12) << "seed " << seed << " r_min " << r_min;
      last = cov;
    }
  }
}

// A smaller d_min is NOT monotone grain by grain (the greedy choice can change and a
// grain lost 0.5 % in testing); it is monotone on average, and a single grain may lose
// at most 1 % of coverage: that is what is claimed and checked.
TEST(Odec, SmallerDminCoversMoreOnAverage) {
  const std::vector<double> d_mins{0.08, 0.04, 0.02, 0.01};
  std::vector<double> mean(d_mins.size(), 0.0);
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    const Polygon p = grain(0.12, seed);
    double last = 0.0;
    for (std::size_t k = 0; k < d_mins.size(); ++k) {
      OdecParams op;
      op.d_min = d_mins[k];
      const double cov = odec_quality(p, 1.0, odec_cluster(p, 1.0, op)).coverage;
      EXPECT_GE(cov, last - 0.01) << "seed " << seed << " d_min " << d_mins[k];
      mean[k] += cov / 15;
      last = cov;
    }
  }
  for (std::size_t k = 1; k < d_mins.size(); ++k) EXPECT_GT(mean[k], mean[k - 1]);
}

TEST(Odec, DefaultsGiveAGoodGrain) {
  // The acceptance figures of the issue on 100 grains at D3 = 0.12 (bench: 2500).
  double circles = 0.0, coverage = 0.0, outside = 0.0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const Polygon p = grain(0.12, seed);
    const OdecQuality q = odec_quality(p, 1.0, odec_cluster(p, 1.0));
    circles += q.n_circles, coverage += q.coverage, outside += q.outside_area;
    EXPECT_LE(q.n_circles, 20);
    EXPECT_GT(q.coverage, 0.98);
  }
  EXPECT_LT(circles / 100, 14.0);
  EXPECT_GT(coverage / 100, 0.988);
  EXPECT_LT(outside / 100, 1e-3);
}

TEST(Odec, DeterministicAndValidated) {
  const Polygon p = grain(0.12, 9);
  OdecParams op;
  op.seed = 42;
  const auto a = odec_cluster(p, 1.0, op), b = odec_cluster(p, 1.0, op);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].c == b[i].c && a[i].r == b[i].r);
  op.p_max = 1.0;
  EXPECT_THROW(odec_cluster(p, 1.0, op), std::invalid_argument);
  op.p_max = 0.0;
  op.d_min = -0.1;
  EXPECT_THROW(odec_cluster(p, 1.0, op), std::invalid_argument);
  Polygon cw(p.rbegin(), p.rend());
  EXPECT_THROW(odec_cluster(cw, 1.0), std::invalid_argument);
}

// The departure from a disc has a closed form for an ellipse; the shape loss is the
// Hausdorff error in units of it, and 0 for a disc.
TEST(Odec, ShapeDepartureOfAnEllipseAndShapeLoss) {
  Polygon ellipse;
  const double a = 1.2, b = 0.8;
  for (int k = 0; k < 720; ++k) {
    const double t = 2 * M_PI * k / 720;
    ellipse.push_back({a * std::cos(t), b * std::sin(t)});
  }
  EXPECT_NEAR(shape_departure(ellipse, 1.0), 0.5 * (a - b), 1e-12);
  EXPECT_NEAR(shape_departure(ellipse, 2.0), 0.25 * (a - b), 1e-12);
  OdecQuality q;
  q.hausdorff = 0.05;
  EXPECT_NEAR(shape_loss(q, 0.2), 0.25, 1e-15);
  EXPECT_EQ(shape_loss(q, 0.5 * kDiscDeparture), 0.0);
  EXPECT_THROW(shape_departure({}, 1.0), std::invalid_argument);
}

// Fewer circles (larger d_min) lose more of the shape, and a mildly irregular grain loses
// a larger share of its (small) departure than a strongly irregular one at the same d_min.
TEST(Odec, ShapeLossGrowsWithFewerCirclesAndFallsWithIrregularity) {
  auto mean_loss = [](double d3, double d_min) {
    double sum = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const Polygon c = grain(d3, seed);
      OdecParams p;
      p.d_min = d_min;
      sum += shape_loss(odec_quality(c, 1.0, odec_cluster(c, 1.0, p)), shape_departure(c, 1.0));
    }
    return sum / 8;
  };
  const double fine = mean_loss(0.12, 0.005), coarse = mean_loss(0.12, 0.1);
  EXPECT_LT(fine, coarse);
  EXPECT_LT(mean_loss(0.12, 0.015), mean_loss(0.02, 0.015));
  EXPECT_LT(fine, 0.1);
}
