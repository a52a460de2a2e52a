#include "fourier_gen/packing_stats.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdem {

Distribution distribution(const std::vector<double>& values, double lo, double hi, int bins) {
  if (values.empty() || bins < 1 || !(hi > lo))
    throw std::invalid_argument(fmt::format("distribution: {} values, {} bins over [{}, {}]", values.size(), bins, lo, hi));
  Distribution d;
  d.min = *std::min_element(values.begin(), values.end());
  d.max = *std::max_element(values.begin(), values.end());
  double s = 0, s2 = 0;
  for (double v : values) s += v;
  d.mean = s / values.size();
  for (double v : values) s2 += (v - d.mean) * (v - d.mean);
  d.std = std::sqrt(s2 / values.size());
  d.lo = lo;
  d.width = (hi - lo) / bins;
  d.counts.assign(bins, 0);
  for (double v : values) {
    const int k = static_cast<int>(std::floor((v - lo) / d.width));
    ++d.counts[std::clamp(k, 0, bins - 1)];
  }
  return d;
}

AxisOrientation principal_axis(const Polygon& poly) {
  // Second moments about the first vertex by the shoelace formulas, then shifted to the
  // centroid (parallel-axis theorem).
  const Vec2 o = poly.front();
  double a2 = 0, cx = 0, cy = 0, ixx = 0, iyy = 0, ixy = 0;  // ixx = ∫x², iyy = ∫y²
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 p = poly[i] - o, q = poly[(i + 1) % poly.size()] - o;
    const double cr = p.x() * q.y() - q.x() * p.y();
    a2 += cr;
    cx += (p.x() + q.x()) * cr;
    cy += (p.y() + q.y()) * cr;
    ixx += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * cr;
    iyy += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * cr;
    ixy += (p.x() * q.y() + 2 * p.x() * p.y() + 2 * q.x() * q.y() + q.x() * p.y()) * cr;
  }
  const double A = a2 / 2;
  const double gx = cx / (3 * a2), gy = cy / (3 * a2);
  const double sxx = ixx / 12 - A * gx * gx, syy = iyy / 12 - A * gy * gy, sxy = ixy / 24 - A * gx * gy;
  // Major axis of the area spread: the direction maximising ∫(x·e)² dA.
  const double diff = sxx - syy;
  const double ang = 0.5 * std::atan2(2 * sxy, diff);
  const double tr = sxx + syy, dev = std::hypot(diff, 2 * sxy);
  return {ang <= -M_PI / 2 ? ang + M_PI : ang, tr != 0 ? dev / tr : 0.0};
}

Isotropy axial_isotropy(const std::vector<double>& angles) {
  Isotropy r;
  r.n = static_cast<int>(angles.size());
  if (angles.empty()) return r;
  double c = 0, s = 0;
  for (double a : angles) {
    c += std::cos(2 * a);
    s += std::sin(2 * a);
  }
  c /= r.n;
  s /= r.n;
  const double R = std::hypot(c, s);
  r.a = 2 * R;
  r.direction = 0.5 * std::atan2(s, c);
  r.rayleigh_p = std::exp(-r.n * R * R);
  r.a_isotropic_noise = 2 * std::sqrt(M_PI / (4.0 * r.n));
  return r;
}

nlohmann::json to_json(const Distribution& d) {
  return {{"min", d.min}, {"max", d.max}, {"mean", d.mean}, {"std", d.std},
          {"hist_lo", d.lo}, {"hist_width", d.width}, {"hist_counts", d.counts}};
}

nlohmann::json to_json(const Isotropy& i) {
  return {{"n", i.n}, {"a", i.a}, {"direction", i.direction}, {"rayleigh_p", i.rayleigh_p},
          {"a_isotropic_noise", i.a_isotropic_noise}};
}

}  // namespace fdem

namespace fdem {
std::string histogram_text(const Distribution& d, double scale, int precision) {
  std::string s;
  const int most = std::max(1, *std::max_element(d.counts.begin(), d.counts.end()));
  for (std::size_t k = 0; k < d.counts.size(); ++k) {
    const double a = (d.lo + k * d.width) * scale, b = (d.lo + (k + 1) * d.width) * scale;
    s += fmt::format("  [{:.{}f}, {:.{}f}) {:6d} {}\n", a, precision, b, precision, d.counts[k],
                     std::string(static_cast<std::size_t>(40.0 * d.counts[k] / most), '#'));
  }
  return s;
}
}  // namespace fdem
