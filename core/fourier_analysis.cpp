#include "core/fourier_analysis.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <fmt/format.h>

#include "core/polygon_kernel.h"

namespace fdem {

std::vector<double> polar_radii(const Polygon& contour, const Vec2& origin, int n_angles) {
  if (contour.size() < 3) throw std::invalid_argument("analysis: contour has fewer than 3 points");
  if (n_angles < 8) throw std::invalid_argument(fmt::format("analysis: N = {} angles is too few (>= 8)", n_angles));
  const std::size_t m = contour.size();
  std::vector<double> r(n_angles, -1.0);
  for (int i = 0; i < n_angles; ++i) {
    const double t = 2.0 * M_PI * i / n_angles;
    const Vec2 d(std::cos(t), std::sin(t));
    for (std::size_t k = 0; k < m; ++k) {
      // Ray origin + s d against edge a + u (b − a), u in [0, 1): Cramer's rule.
      const Vec2 a = contour[k] - origin, e = contour[(k + 1) % m] - contour[k];
      const double den = d.x() * (-e.y()) + e.x() * d.y();  // det[d, −e]
      if (den == 0.0) continue;                             // parallel: the neighbours catch it
      const double s = (a.x() * (-e.y()) + e.x() * a.y()) / den;
      const double u = (d.x() * a.y() - d.y() * a.x()) / den;
      // A small overlap at the ends: a ray through a vertex must hit one of its two edges
      // despite round-off (a double hit is harmless, only the farthest is kept).
      if (s > 0.0 && u >= -1e-12 && u <= 1.0 + 1e-12 && s > r[i]) r[i] = s;
    }
    if (r[i] <= 0.0)
      throw std::invalid_argument(fmt::format(
          "analysis: the ray at theta = {:.4f} rad from ({:.6g}, {:.6g}) misses the contour "
          "(origin outside the polygon?)", t, origin.x(), origin.y()));
  }
  return r;
}

ContourAnalysis analyze_contour_about(const Polygon& contour, const Vec2& origin, int n_angles, int n_max) {
  if (n_max < 1 || n_max > n_angles / 2)
    throw std::invalid_argument(fmt::format("analysis: n_max = {} must be in 1..N/2 = {}", n_max, n_angles / 2));
  const std::vector<double> r = polar_radii(contour, origin, n_angles);
  ContourAnalysis out;
  out.origin = origin;
  for (double v : r) out.r0 += v;
  out.r0 /= n_angles;
  out.shape.spectrum.D.assign(n_max + 1, 0.0);
  out.shape.phase.assign(n_max + 1, 0.0);
  out.shape.spectrum.D[0] = 1.0;
  for (int n = 1; n <= n_max; ++n) {
    double a = 0.0, b = 0.0;
    for (int i = 0; i < n_angles; ++i) {
      const double t = 2.0 * M_PI * i / n_angles;
      a += r[i] * std::cos(n * t);
      b += r[i] * std::sin(n * t);
    }
    a *= 2.0 / n_angles;
    b *= 2.0 / n_angles;
    out.shape.spectrum.D[n] = std::hypot(a, b) / out.r0;
    out.shape.phase[n] = std::atan2(b, a);
  }
  return out;
}

double envelope_area(const Polygon& contour, const Vec2& origin) {
  const std::size_t m = contour.size();
  if (m < 3) throw std::invalid_argument("envelope: contour has fewer than 3 points");
  std::vector<double> angle(m);
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2 v = contour[k] - origin;
    angle[k] = std::atan2(v.y(), v.x());
  }
  std::sort(angle.begin(), angle.end());
  angle.push_back(angle.front() + 2.0 * M_PI);
  double area = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const double lo = angle[i], hi = angle[i + 1];
    if (!(hi > lo)) continue;
    // The farthest edge across the middle ray spans [lo, hi]: no vertex lies inside, and
    // edges of a simple polygon do not cross, so their order along the rays is fixed.
    const double mid = 0.5 * (lo + hi);
    const Vec2 d(std::cos(mid), std::sin(mid));
    double far = -1.0;
    std::size_t edge = m;
    for (std::size_t k = 0; k < m; ++k) {
      const Vec2 a = contour[k] - origin, e = contour[(k + 1) % m] - contour[k];
      const double den = d.x() * (-e.y()) + e.x() * d.y();
      if (den == 0.0) continue;
      const double s = (a.x() * (-e.y()) + e.x() * a.y()) / den;
      const double u = (d.x() * a.y() - d.y() * a.x()) / den;
      if (s > 0.0 && u >= 0.0 && u <= 1.0 && s > far) far = s, edge = k;
    }
    if (edge == m) return INFINITY;
    // Distances along the rays lo and hi to that edge's line: n·(x − a) = 0.
    const Vec2 a = contour[edge] - origin, e = contour[(edge + 1) % m] - contour[edge];
    const Vec2 n(-e.y(), e.x());
    const double h = n.dot(a);
    const double s_lo = h / n.dot(Vec2(std::cos(lo), std::sin(lo))), s_hi = h / n.dot(Vec2(std::cos(hi), std::sin(hi)));
    area += 0.5 * s_lo * s_hi * std::sin(hi - lo);
  }
  return area;
}

NotStarShaped::NotStarShaped(const std::string& what, std::vector<std::size_t> e)
    : std::invalid_argument(what), edges(std::move(e)) {}

Vec2 descriptor_centre(const Polygon& contour) {
  const PolygonProperties pp = polygon_properties(contour);
  const bool ccw = pp.area > 0.0;
  Polygon p = contour;
  if (!ccw) std::reverse(p.begin(), p.end());
  double size = 0.0;
  for (const Vec2& v : p) size = std::max(size, (v - pp.centroid).norm());
  const double tol = kKernelTolerance * size, area = std::abs(pp.area);
  // A centre on (or within round-off of) the boundary sees half of it edge-on.
  const auto envelope_is_the_contour = [&](const Vec2& x) {
    const PolygonDistance d = polygon_distance(p, x);
    return d.inside && d.distance > tol && envelope_area(p, x) <= (1.0 + kMaxEnvelopeExcess) * area;
  };
  // The clearance test settles the usual case in O(m); the envelope only when it fails.
  if (kernel_clearance(p, pp.centroid) > tol || envelope_is_the_contour(pp.centroid)) return pp.centroid;
  const KernelCentre k = polygon_kernel_centre(p);
  if (k.clearance > tol || envelope_is_the_contour(k.point)) return k.point;
  // Edge j of the reversed contour joins its vertices j and j+1, which are the given
  // contour's m−1−j and m−2−j: the given contour's edge m−2−j (mod m).
  const std::size_t m = p.size();
  std::vector<std::size_t> edges;
  for (std::size_t j : k.limiting_edges) edges.push_back(ccw ? j : (2 * m - 2 - j) % m);
  std::sort(edges.begin(), edges.end());
  throw NotStarShaped(not_star_shaped_message(contour, edges), edges);
}

std::string not_star_shaped_message(const Polygon& contour, const std::vector<std::size_t>& edges,
                                    const std::function<std::string(std::size_t)>& name) {
  const auto vertex = [&](std::size_t k) {
    return name ? name(k) : fmt::format("vertex {} ({:.6g}, {:.6g})", k, contour[k].x(), contour[k].y());
  };
  std::string list;
  for (std::size_t i = 0; i < edges.size(); ++i)
    list += fmt::format("{}from {} to {}", i == 0 ? "" : i + 1 == edges.size() ? " and " : ", ", vertex(edges[i]),
                        vertex((edges[i] + 1) % contour.size()));
  const char* all = edges.size() == 1 ? "it" : edges.size() == 2 ? "both" : edges.size() == 3 ? "all three" : "all";
  return fmt::format("not star-shaped: no interior point sees the whole contour, as its Fourier descriptor r(theta) "
                     "needs; no point is on the inner side of {} of the edges {}",
                     all, list);
}

ContourAnalysis analyze_contour(const Polygon& contour, int n_angles, int n_max) {
  return analyze_contour_about(contour, descriptor_centre(contour), n_angles, n_max);
}

}  // namespace fdem
