#include "core/fourier_contour.h"

#include <cmath>
#include <complex>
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
  // Each non-zero mode is a phasor D_n e^{i(nθ − δ_n)} advanced by e^{i nΔθ} per sample:
  // one complex product instead of a cosine per mode and sample (this check dominates
  // the cost of generating a grain). The accumulated round-off over 4096 steps is ~1e-13.
  std::vector<std::complex<double>> z, step;
  for (std::size_t n = 1; n < g.spectrum.D.size(); ++n) {
    if (g.spectrum.D[n] == 0.0) continue;
    z.push_back(std::polar(g.spectrum.D[n], -g.phase[n]));
    step.push_back(std::polar(1.0, 2.0 * M_PI * static_cast<double>(n) / samples));
  }
  RadiusMinimum m{INFINITY, 0.0};
  for (int i = 0; i < samples; ++i) {
    double r = 1.0;
    for (std::size_t k = 0; k < z.size(); ++k) {
      r += z[k].real();
      z[k] *= step[k];
    }
    if (r < m.value) m = {r, 2.0 * M_PI * i / samples};
  }
  return m;
}

Polygon grain_contour_polar(const GrainShape& g, double r0, int n_points) {
  if (n_points < 8) throw std::invalid_argument(fmt::format("contour: N = {} points is too few (>= 8)", n_points));
  if (!(r0 > 0.0) || !std::isfinite(r0)) throw std::invalid_argument(fmt::format("contour: r0 = {} must be > 0", r0));
  const RadiusMinimum m = min_normalised_radius(g, std::max(4096, 32 * n_points));
  if (!(m.value > 0.0)) {
    // Name the mode that pulls the radius down most at the offending angle.
    int worst = 1;
    double worst_term = 0.0;
    for (std::size_t n = 1; n < g.spectrum.D.size(); ++n) {
      const double term = g.spectrum.D[n] * std::cos(n * m.theta - g.phase[n]);
      if (term < worst_term) worst_term = term, worst = static_cast<int>(n);
    }
    throw std::invalid_argument(fmt::format(
        "invalid spectrum: r(theta)/r0 = {:.4g} <= 0 at theta = {:.4f} rad; mode n = {} "
        "(D_{} = {:.4g}) contributes {:.4g} there; reduce the D_n amplitudes",
        m.value, m.theta, worst, worst, g.spectrum.D[worst], worst_term));
  }
  Polygon p(n_points);
  for (int i = 0; i < n_points; ++i) {
    const double t = 2.0 * M_PI * i / n_points;
    const double r = r0 * normalised_radius(g, t);
    p[i] = Vec2(r * std::cos(t), r * std::sin(t));
  }
  // Vertices at increasing angles with r > 0 form a star-shaped polygon about the
  // origin, which is always simple: no self-intersection test is needed.
  return p;
}

Polygon grain_contour(const GrainShape& g, double r0, int n_points) {
  Polygon p = grain_contour_polar(g, r0, n_points);
  const Vec2 c = polygon_properties(p).centroid;
  for (Vec2& v : p) v -= c;
  return p;
}

}  // namespace fdem
