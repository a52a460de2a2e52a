#include "core/polygon.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdem {

PolygonProperties polygon_properties(const Polygon& poly) {
  if (poly.size() < 3) throw std::invalid_argument("polygon_properties: fewer than 3 vertices");
  // Shoelace sums about the first vertex, which keeps round-off small for grains far
  // from the origin (world coordinates of a packing).
  const Vec2 o = poly.front();
  double a2 = 0.0, cx6 = 0.0, cy6 = 0.0, jxx12 = 0.0, jyy12 = 0.0, jxy24 = 0.0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = poly[i] - o;
    const Vec2 q = poly[(i + 1) % n] - o;
    const double cr = p.x() * q.y() - q.x() * p.y();
    a2 += cr;
    cx6 += (p.x() + q.x()) * cr;
    cy6 += (p.y() + q.y()) * cr;
    jyy12 += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * cr;  // ∫x² dA
    jxx12 += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * cr;  // ∫y² dA
    jxy24 += (p.x() * q.y() + 2 * p.x() * p.y() + 2 * q.x() * q.y() + q.x() * p.y()) * cr;  // ∫xy dA
  }
  PolygonProperties r;
  r.area = 0.5 * a2;
  if (r.area == 0.0) throw std::invalid_argument("polygon_properties: zero area");
  const Vec2 c_rel(cx6 / (3.0 * a2), cy6 / (3.0 * a2));
  r.centroid = o + c_rel;
  // Parallel-axis shift from o to the centroid.
  r.sxx = jyy12 / 12.0 - r.area * c_rel.x() * c_rel.x();
  r.syy = jxx12 / 12.0 - r.area * c_rel.y() * c_rel.y();
  r.sxy = jxy24 / 24.0 - r.area * c_rel.x() * c_rel.y();
  r.polar_moment_centroid = r.sxx + r.syy;
  return r;
}

RigidBodyProperties prism_properties(const PolygonProperties& props, double thickness,
                                     double density) {
  if (!(thickness > 0.0) || !(density > 0.0))
    throw std::invalid_argument("prism_properties: thickness and density must be > 0");
  // A clockwise polygon has all its moments negated: normalise the sign with the area's.
  const double sgn = props.area < 0.0 ? -1.0 : 1.0;
  const double rho_t = thickness * density;
  RigidBodyProperties b;
  b.mass = sgn * props.area * rho_t;
  b.inertia_zz = sgn * props.polar_moment_centroid * rho_t;
  const double slab = b.mass * thickness * thickness / 12.0;
  b.inertia_tensor[0] = sgn * props.syy * rho_t + slab;  // Ixx = ρ∫(y²+z²)dV
  b.inertia_tensor[1] = -sgn * props.sxy * rho_t;        // Ixy = −ρ∫xy dV
  b.inertia_tensor[3] = sgn * props.sxx * rho_t + slab;  // Iyy
  b.inertia_tensor[5] = b.inertia_zz;                    // Izz
  return b;
}

namespace {
double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = orient(c, d, a), d2 = orient(c, d, b);
  const double d3 = orient(a, b, c), d4 = orient(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}
}  // namespace

bool polygon_is_simple(const Polygon& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  // Two edges can cross only if their x ranges overlap: sweep the edges by their
  // lowest x, comparing each with those that start before it ends (same answer as
  // testing every pair of non-adjacent edges; close to n log n for a grain contour).
  struct Edge {
    double x0, x1, y0, y1;
    std::size_t i;
  };
  std::vector<Edge> e(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    e[i] = {std::min(a.x(), b.x()), std::max(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.y(), b.y()), i};
  }
  std::sort(e.begin(), e.end(), [](const Edge& p, const Edge& q) { return p.x0 < q.x0; });
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t m = k + 1; m < n && e[m].x0 <= e[k].x1; ++m) {
      if (e[m].y0 > e[k].y1 || e[k].y0 > e[m].y1) continue;
      const std::size_t i = std::min(e[k].i, e[m].i), j = std::max(e[k].i, e[m].i);
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges
      if (segments_cross(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n])) return false;
    }
  return true;
}

bool polygon_contains(const Polygon& poly, const Vec2& x) {
  bool inside = false;
  for (std::size_t j = 0, k = poly.size() - 1; j < poly.size(); k = j++) {
    const Vec2& a = poly[k];
    const Vec2& b = poly[j];
    if ((b.y() > x.y()) != (a.y() > x.y()) &&
        x.x() < a.x() + (x.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

PolygonDistance polygon_distance(const Polygon& poly, const Vec2& x) {
  double d2 = INFINITY;
  for (std::size_t j = 0, k = poly.size() - 1; j < poly.size(); k = j++)
    d2 = std::min(d2, squared_segment_distance(poly[k], poly[j], x));
  return {std::sqrt(d2), polygon_contains(poly, x)};
}

}  // namespace fdem
