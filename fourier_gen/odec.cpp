// ODEC clustering. For every contour vertex P the largest circle tangent at P on the
// inner side is computed once (it depends only on the geometry); circles are then taken
// greedily, largest first, among the points not yet covered. Taking the largest first
// (rather than Packing2D's random order) gives fewer circles for the same coverage, and
// makes the result monotone: a smaller p_max or r_min only appends circles.
#include "fourier_gen/odec.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

namespace fdem {

void check_odec_params(const OdecParams& p) {
  if (!std::isfinite(p.d_min) || p.d_min < 0.0)
    throw std::invalid_argument(fmt::format("ODEC: d_min = {} must be finite and >= 0 (× r0)", p.d_min));
  if (!std::isfinite(p.r_min) || p.r_min < 0.0)
    throw std::invalid_argument(fmt::format("ODEC: r_min = {} must be finite and >= 0 (× r0)", p.r_min));
  if (!(p.p_max >= 0.0 && p.p_max < 1.0))
    throw std::invalid_argument(fmt::format("ODEC: p_max = {} must be in [0, 1)", p.p_max));
}

namespace {

// Radius of the largest circle tangent at contour[i] with centre on the inward normal n
// that contains no other vertex and crosses no edge not incident to i. Closed forms:
// a vertex Q lies on the circle when R = |Q−P|² / (2 (Q−P)·n); the circle touches the
// line of an edge (unit normal m towards P, P at distance s0) when R = s0 / (1 − n·m),
// which counts only if the touching point is inside the edge (else a vertex limits it).
double inscribed_radius(const Polygon& poly, std::size_t i, const Vec2& n) {
  const std::size_t m = poly.size();
  const Vec2 P = poly[i];
  double R = INFINITY;
  for (std::size_t j = 0; j < m; ++j) {
    if (j == i) continue;
    const Vec2 q = poly[j] - P;
    const double qn = q.dot(n);
    if (qn > 0.0) R = std::min(R, q.squaredNorm() / (2.0 * qn));
  }
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t k = (j + 1) % m;
    if (j == i || k == i) continue;
    const Vec2 A = poly[j], e = poly[k] - A;
    const double len2 = e.squaredNorm();
    if (len2 == 0.0) continue;
    Vec2 mu(-e.y(), e.x());
    mu /= std::sqrt(len2);
    double s0 = (P - A).dot(mu);
    if (s0 < 0.0) {
      mu = -mu;
      s0 = -s0;
    }
    const double k_n = n.dot(mu);
    if (s0 == 0.0 || k_n >= 1.0) continue;
    const double Rl = s0 / (1.0 - k_n);
    if (Rl >= R) continue;
    const Vec2 foot = P + Rl * n - Rl * mu;
    const double u = (foot - A).dot(e) / len2;
    if (u > 0.0 && u < 1.0) R = Rl;
  }
  return R;
}

}  // namespace

std::vector<Circle> odec_cluster(const Polygon& contour, double r0, const OdecParams& p) {
  check_odec_params(p);
  if (!(r0 > 0.0)) throw std::invalid_argument(fmt::format("ODEC: r0 = {} must be > 0", r0));
  const std::size_t m = contour.size();
  if (m < 3) throw std::invalid_argument("ODEC: contour has fewer than 3 points");
  if (polygon_properties(contour).area <= 0.0)
    throw std::invalid_argument("ODEC: contour must be counter-clockwise (negative area)");

  std::vector<Vec2> normal(m);
  std::vector<double> radius(m);
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 t = (contour[(i + 1) % m] - contour[(i + m - 1) % m]).normalized();
    normal[i] = Vec2(-t.y(), t.x());  // left of travel = interior for a CCW contour
    radius[i] = inscribed_radius(contour, i, normal[i]);
  }

  // Largest radius first; equal radii in an order drawn from the seed.
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(p.seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return radius[a] > radius[b]; });

  std::vector<char> covered(m, 0);
  std::size_t n_uncovered = m;
  const double band = p.d_min * r0, r_floor = p.r_min * r0;
  std::vector<Circle> circles;
  for (std::size_t i : order) {
    if (static_cast<double>(n_uncovered) <= p.p_max * static_cast<double>(m)) break;
    if (covered[i]) continue;
    if (radius[i] < r_floor) break;  // sorted: every remaining circle is smaller still
    const Circle c{contour[i] + radius[i] * normal[i], radius[i]};
    circles.push_back(c);
    const double reach2 = (c.r + band) * (c.r + band);
    for (std::size_t j = 0; j < m; ++j)
      if (!covered[j] && (contour[j] - c.c).squaredNorm() <= reach2) {
        covered[j] = 1;
        --n_uncovered;
      }
    if (!covered[i]) {  // P lies on its own circle; round-off must not leave it uncovered
      covered[i] = 1;
      --n_uncovered;
    }
  }
  if (circles.empty())
    throw std::invalid_argument(fmt::format(
        "ODEC: no circle larger than r_min = {} r0 fits in the contour; lower r_min", p.r_min));
  return circles;
}

}  // namespace fdem
