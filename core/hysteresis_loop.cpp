#include "core/hysteresis_loop.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fdem {

HysteresisLoop hysteresis_loop(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 3)
    throw std::invalid_argument("hysteresis_loop: a loop needs at least 3 points, got " +
                                std::to_string(points.size()));
  HysteresisLoop loop;
  std::size_t lo = 0, hi = 0;
  double area = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[(i + 1) % points.size()];
    area += 0.5 * (a.y() + b.y()) * (b.x() - a.x());  // trapezoid: ∫ q dε along the segment
    if (a.x() < points[lo].x()) lo = i;
    if (a.x() > points[hi].x()) hi = i;
    loop.stress_min = i == 0 ? a.y() : std::min(loop.stress_min, a.y());
    loop.stress_max = i == 0 ? a.y() : std::max(loop.stress_max, a.y());
  }
  loop.dissipated = area;
  loop.strain_min = points[lo].x();
  loop.strain_max = points[hi].x();
  const double strain_amplitude = 0.5 * (points[hi].x() - points[lo].x());
  const double stress_amplitude = 0.5 * (points[hi].y() - points[lo].y());
  loop.stored = 0.5 * stress_amplitude * strain_amplitude;
  loop.damping_ratio = loop.stored > 0.0 ? loop.dissipated / (4.0 * M_PI * loop.stored)
                                         : std::numeric_limits<double>::quiet_NaN();
  return loop;
}

}  // namespace fdem
