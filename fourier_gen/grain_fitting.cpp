#include "fourier_gen/grain_fitting.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fdem {

double max_scale_at_angle(const Polygon& unit_contour, const VoronoiCell& cell, double clearance,
                          double alpha) {
  // n·(s R u) <= d − clearance·s  ⇔  s <= d / (n·R u + clearance) when the denominator
  // is positive; rotating the normals by −alpha instead of every vertex by +alpha.
  const double c = std::cos(alpha), sn = std::sin(alpha);
  double s = std::numeric_limits<double>::infinity();
  for (const HalfPlane& h : cell.sides) {
    const Vec2 m(c * h.n.x() + sn * h.n.y(), -sn * h.n.x() + c * h.n.y());
    double reach = 0.0;
    for (const Vec2& u : unit_contour) reach = std::max(reach, m.dot(u));
    s = std::min(s, h.d / (reach + clearance));
  }
  return s;
}

GrainFit fit_grain_in_cell(const Polygon& unit_contour, const VoronoiCell& cell, double clearance,
                           int n_angles) {
  if (n_angles < 1 || !(clearance >= 0) || cell.sides.empty())
    throw std::invalid_argument("fit_grain_in_cell: need n_angles >= 1, clearance >= 0 and a non-empty cell");
  const double step = 2.0 * M_PI / n_angles;
  GrainFit best;
  for (int k = 0; k < n_angles; ++k) {
    const double a = k * step, s = max_scale_at_angle(unit_contour, cell, clearance, a);
    if (s > best.scale) best = {a, s};
  }
  // Golden-section search on [best − step, best + step]: the fit is piecewise smooth in
  // alpha, and the coarse scan has bracketed its best local maximum.
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = best.alpha - step, hi = best.alpha + step;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = max_scale_at_angle(unit_contour, cell, clearance, x1);
  double f2 = max_scale_at_angle(unit_contour, cell, clearance, x2);
  for (int it = 0; it < 16; ++it) {
    if (f1 > f2) {
      hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo);
      f1 = max_scale_at_angle(unit_contour, cell, clearance, x1);
    } else {
      lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo);
      f2 = max_scale_at_angle(unit_contour, cell, clearance, x2);
    }
  }
  if (f1 > best.scale) best = {x1, f1};
  if (f2 > best.scale) best = {x2, f2};
  best.alpha = std::remainder(best.alpha, 2.0 * M_PI);
  return best;
}

}  // namespace fdem
