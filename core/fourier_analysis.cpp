#include "core/fourier_analysis.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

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

ContourAnalysis analyze_contour(const Polygon& contour, int n_angles, int n_max) {
  return analyze_contour_about(contour, polygon_properties(contour).centroid, n_angles, n_max);
}

}  // namespace fdem
