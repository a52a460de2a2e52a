#include "core/shape_indices.h"

#include "core/convex_hull.h"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>

namespace fdem {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The polygon's area (> 0), refusing what has none to measure.
double checked_area(const Polygon& poly) {
  if (poly.size() < 3)
    throw std::invalid_argument(fmt::format("shape indices: {} vertices, need >= 3", poly.size()));
  for (const Vec2& v : poly)
    if (!v.allFinite()) throw std::invalid_argument(fmt::format("shape indices: vertex ({}, {}) is not finite", v.x(), v.y()));
  const double a = std::abs(polygon_properties(poly).area);
  if (!(a > 0.0)) throw std::invalid_argument("shape indices: the polygon has zero area");
  return a;
}

Polygon counter_clockwise(Polygon poly) {
  if (polygon_properties(poly).area < 0.0) std::reverse(poly.begin(), poly.end());
  return poly;
}

double hull_area(const Polygon& hull) { return std::abs(polygon_properties(hull).area); }

FeretDiameters calipers(const Polygon& hull) {
  const std::size_t m = hull.size();
  // Twice the area of triangle (edge i, vertex k): the edge's length times k's height.
  const auto height2 = [&](std::size_t i, std::size_t k) {
    return cross(hull[(i + 1) % m] - hull[i], hull[k % m] - hull[i]);
  };
  FeretDiameters f{0.0, INFINITY};
  std::size_t j = 1;
  for (std::size_t i = 0; i < m; ++i) {
    // The vertex farthest from edge i's line moves forward as i does (rotating calipers).
    while (height2(i, j + 1) > height2(i, j)) ++j;
    const double len = (hull[(i + 1) % m] - hull[i]).norm();
    f.min = std::min(f.min, height2(i, j) / len);
    f.max = std::max({f.max, (hull[j % m] - hull[i]).norm(), (hull[j % m] - hull[(i + 1) % m]).norm()});
  }
  return f;
}

struct Cell {
  Vec2 centre;
  double half = 0.0, distance = 0.0, bound = 0.0;  // bound: no point of the cell is farther inside
};

Cell cell_at(const Polygon& poly, const Vec2& centre, double half) {
  const double d = polygon_distance(poly, centre).signed_inside();
  return {centre, half, d, d + half * std::sqrt(2.0)};
}

// The points equally spaced in arc length along the closed polygon, the first at vertex 0.
std::vector<Vec2> resampled(const Polygon& poly, int points) {
  const std::size_t n = poly.size();
  std::vector<double> s(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) s[k + 1] = s[k] + (poly[(k + 1) % n] - poly[k]).norm();
  std::vector<Vec2> out;
  out.reserve(points);
  std::size_t k = 0;
  for (int i = 0; i < points; ++i) {
    const double at = s[n] * i / points;
    while (k + 1 < n && s[k + 1] <= at) ++k;
    const double len = s[k + 1] - s[k];
    out.push_back(poly[k] + (len > 0 ? (at - s[k]) / len : 0.0) * (poly[(k + 1) % n] - poly[k]));
  }
  return out;
}

std::vector<Vec2> gaussian_smoothed(const std::vector<Vec2>& p, double sigma_points) {
  const int n = static_cast<int>(p.size());
  const int reach = std::min(n / 2, static_cast<int>(std::ceil(3.0 * sigma_points)));
  std::vector<double> w(reach + 1);
  double total = 0.0;
  for (int j = 0; j <= reach; ++j) {
    w[j] = sigma_points > 0 ? std::exp(-0.5 * j * j / (sigma_points * sigma_points)) : (j == 0);
    total += j == 0 ? w[j] : 2 * w[j];
  }
  std::vector<Vec2> out(n, Vec2::Zero());
  for (int i = 0; i < n; ++i) {
    for (int j = -reach; j <= reach; ++j) out[i] += w[std::abs(j)] * p[((i + j) % n + n) % n];
    out[i] /= total;
  }
  return out;
}

Roundness roundness_with(const Polygon& ccw, double inscribed_radius, const RoundnessOptions& opt) {
  if (opt.points < 8 || !(opt.smoothing >= 0.0 && opt.smoothing < 0.5) || opt.min_corner_points < 1 ||
      !(opt.min_corner_turn >= 0.0 && opt.min_corner_turn < 2 * M_PI))
    throw std::invalid_argument(fmt::format("wadell_roundness: points = {} (need >= 8), smoothing = {} (need 0..0.5), "
                                            "min_corner_points = {} (need >= 1), min_corner_turn = {} (need 0..2π)",
                                            opt.points, opt.smoothing, opt.min_corner_points, opt.min_corner_turn));
  const std::vector<Vec2> q = gaussian_smoothed(resampled(ccw, opt.points), opt.smoothing * opt.points);
  const int n = static_cast<int>(q.size());
  std::vector<double> kappa(n), ds(n);
  for (int i = 0; i < n; ++i) {
    const Vec2 &a = q[(i + n - 1) % n], &b = q[i], &c = q[(i + 1) % n];
    const double ab = (b - a).norm(), bc = (c - b).norm(), ac = (c - a).norm();
    // Signed curvature of the circle through a, b, c (> 0 where the outline is convex).
    kappa[i] = ab * bc * ac > 0 ? 2.0 * cross(b - a, c - b) / (ab * bc * ac) : 0.0;
    ds[i] = 0.5 * (ab + bc);
  }
  Roundness r;
  r.inscribed_radius = inscribed_radius;
  const auto corner = [&](int i) { return kappa[i % n] * inscribed_radius > 1.0; };
  // Start the scan where no corner is, so that no corner is cut in two.
  int start = 0;
  while (start < n && corner(start)) ++start;
  double radius_sum = 0.0;
  if (start == n) {  // all of it sharper than R_in: only round-off makes a circle so
    r.corners = 1;
    radius_sum = inscribed_radius;
  }
  for (int i = start; start < n && i < start + n;) {
    if (!corner(i)) {
      ++i;
      continue;
    }
    int count = 0;
    double length = 0.0, turn = 0.0;
    for (; i < start + n && corner(i); ++i, ++count) {
      length += ds[i % n];
      turn += kappa[i % n] * ds[i % n];
    }
    if (count < opt.min_corner_points || turn < opt.min_corner_turn) continue;
    ++r.corners;
    radius_sum += std::min(length / turn, inscribed_radius);
  }
  if (r.corners > 0) r.roundness = radius_sum / r.corners / inscribed_radius;
  return r;
}

}  // namespace

double polygon_perimeter(const Polygon& poly) {
  double p = 0.0;
  for (std::size_t k = 0; k < poly.size(); ++k) p += (poly[(k + 1) % poly.size()] - poly[k]).norm();
  return p;
}

double principal_aspect_ratio(const Polygon& poly) {
  checked_area(poly);
  const PolygonProperties pp = polygon_properties(poly);
  Eigen::Matrix2d m;
  m << pp.sxx, pp.sxy, pp.sxy, pp.syy;
  const Eigen::Vector2d lambda = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(m / pp.area).eigenvalues();
  return std::sqrt(lambda(1) / lambda(0));
}

FeretDiameters feret_diameters(const Polygon& poly) {
  checked_area(poly);
  return calipers(convex_hull(poly));
}

double circularity(const Polygon& poly) {
  const double a = checked_area(poly), p = polygon_perimeter(poly);
  return 4.0 * M_PI * a / (p * p);
}

double solidity(const Polygon& poly) { return checked_area(poly) / hull_area(convex_hull(poly)); }

Circle largest_inscribed_circle(const Polygon& poly, double tolerance) {
  checked_area(poly);
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throw std::invalid_argument(fmt::format("largest_inscribed_circle: tolerance = {} must be in (0, 1)", tolerance));
  Vec2 lo = poly.front(), hi = poly.front();
  for (const Vec2& v : poly) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const Vec2 extent = hi - lo;
  const double precision = tolerance * extent.maxCoeff(), side = extent.minCoeff();
  const auto looser = [](const Cell& a, const Cell& b) { return a.bound < b.bound; };
  std::priority_queue<Cell, std::vector<Cell>, decltype(looser)> queue(looser);
  for (double x = lo.x(); x < hi.x(); x += side)
    for (double y = lo.y(); y < hi.y(); y += side) queue.push(cell_at(poly, Vec2(x + side / 2, y + side / 2), side / 2));
  Cell best = cell_at(poly, polygon_properties(poly).centroid, 0.0);
  while (!queue.empty()) {
    const Cell c = queue.top();
    queue.pop();
    if (c.distance > best.distance) best = c;
    if (c.bound - best.distance <= precision) continue;
    const double h = c.half / 2;
    for (const Vec2& d : {Vec2(-h, -h), Vec2(h, -h), Vec2(-h, h), Vec2(h, h)}) queue.push(cell_at(poly, c.centre + d, h));
  }
  return {best.centre, best.distance};
}

double sphericity(const Polygon& poly) {
  return largest_inscribed_circle(poly).r / smallest_enclosing_circle(poly).r;
}

Roundness wadell_roundness(const Polygon& poly, const RoundnessOptions& opt) {
  checked_area(poly);
  return roundness_with(counter_clockwise(poly), largest_inscribed_circle(poly).r, opt);
}

Polygon smoothed_outline(const Polygon& poly, double sigma) {
  checked_area(poly);
  if (!(sigma > 0.0) || !std::isfinite(sigma))
    throw std::invalid_argument(fmt::format("smoothed_outline: sigma = {} must be > 0", sigma));
  const double points = std::ceil(polygon_perimeter(poly) / (0.5 * sigma));
  if (points > 1e7) throw std::invalid_argument(fmt::format("smoothed_outline: sigma = {} is too small for the outline", sigma));
  const int n = std::max(16, static_cast<int>(points));
  return gaussian_smoothed(resampled(counter_clockwise(poly), n), sigma / (polygon_perimeter(poly) / n));
}

ShapeIndices shape_indices(const Polygon& poly) {
  const double area = checked_area(poly), perimeter = polygon_perimeter(poly);
  const Polygon hull = convex_hull(poly);
  const FeretDiameters feret = calipers(hull);
  const double inscribed = largest_inscribed_circle(poly).r;
  ShapeIndices s;
  s.aspect_ratio = principal_aspect_ratio(poly);
  s.feret_ratio = feret.max / feret.min;
  s.circularity = 4.0 * M_PI * area / (perimeter * perimeter);
  s.solidity = area / hull_area(hull);
  s.roundness = roundness_with(counter_clockwise(poly), inscribed, {}).roundness;
  s.sphericity = inscribed / smallest_enclosing_circle(hull).r;
  return s;
}

const std::vector<std::string>& shape_index_names() {
  static const std::vector<std::string> names{"aspect_ratio", "feret_ratio", "circularity",
                                              "solidity",     "roundness",   "sphericity"};
  return names;
}

std::vector<double> shape_index_values(const ShapeIndices& s) {
  return {s.aspect_ratio, s.feret_ratio, s.circularity, s.solidity, s.roundness, s.sphericity};
}

}  // namespace fdem
