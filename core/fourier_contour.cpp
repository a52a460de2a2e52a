#include "core/fourier_contour.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fdem {

GrainShape random_grain_shape(const Spectrum& s, std::mt19937_64& rng) {
  GrainShape g{s, std::vector<double>(s.D.size(), 0.0)};
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (std::size_t n = 1; n < s.D.size(); ++n) g.phase[n] = u(rng);
  return g;
}

double normalised_radius(const GrainShape& g, double theta) {
  double r = 1.0;
  for (std::size_t n = 1; n < g.spectrum.D.size(); ++n)
    if (g.spectrum.D[n] != 0.0) r += g.spectrum.D[n] * std::cos(n * theta - g.phase[n]);
  return r;
}

RadiusMinimum min_normalised_radius(const GrainShape& g, int samples) {
  RadiusMinimum m{INFINITY, 0.0};
  for (int i = 0; i < samples; ++i) {
    const double t = 2.0 * M_PI * i / samples;
    const double r = normalised_radius(g, t);
    if (r < m.value) m = {r, t};
  }
  return m;
}

Polygon grain_contour_polar(const GrainShape& g, double r0, int n_points) {
  if (n_points < 8) throw std::invalid_argument(fmt::format("contour: N = {} points is too few (>= 8)", n_points));
  if (!(r0 > 0.0) || !std::isfinite(r0)) throw std::invalid_argument(fmt::format("contour: r0 = {} must be > 0", r0));
  const RadiusMinimum m = min_normalised_radius(g, std::max(4096, 32 * n_points));
  if (!(m.value > 0.0))
    throw std::invalid_argument(fmt::format(
        "invalid spectrum: r(theta)/r0 = {:.4g} <= 0 at theta = {:.4f} rad (sum of D_n = {:.4g}); "
        "reduce the D_n amplitudes", m.value, m.theta, [&] { double s = 0; for (std::size_t n = 1; n < g.spectrum.D.size(); ++n) s += g.spectrum.D[n]; return s; }()));
  Polygon p(n_points);
  for (int i = 0; i < n_points; ++i) {
    const double t = 2.0 * M_PI * i / n_points;
    const double r = r0 * normalised_radius(g, t);
    p[i] = Vec2(r * std::cos(t), r * std::sin(t));
  }
  if (!polygon_is_simple(p))
    throw std::invalid_argument("invalid spectrum: the sampled contour self-intersects; use more points or smaller D_n");
  return p;
}

Polygon grain_contour(const GrainShape& g, double r0, int n_points) {
  Polygon p = grain_contour_polar(g, r0, n_points);
  const Vec2 c = polygon_properties(p).centroid;
  for (Vec2& v : p) v -= c;
  return p;
}

}  // namespace fdem
