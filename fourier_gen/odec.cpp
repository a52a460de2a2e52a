// ODEC clustering. For every contour point P (edge midpoint) the largest circle tangent at P on the
// inner side is computed once (it depends only on the geometry), with the set of contour
// points it would mark as covered. Circles are then taken greedily among the uncovered
// points: the one that covers most still-uncovered points first (set-cover greedy), the
// larger on ties. Measured on D3 = 0.12 grains this needs fewer circles for the same
// area coverage than Packing2D's random order or a largest-first order, and is
// deterministic. A smaller p_max only appends circles (the sequence is the same).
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

// Radius of the largest circle tangent to edge i at its midpoint P (centre on the edge's
// inward normal n) that contains no vertex and crosses no edge. Tangency at edge
// midpoints rather than at vertices: a circle tangent at a convex vertex must cross one
// of the two edges there, while one tangent to an edge can lie exactly inside (a
// regular polygon then gets its inscribed circle). Closed forms: vertex Q lies on the
// circle when R = |Q−P|² / (2 (Q−P)·n); the circle touches the line of edge j (unit
// normal m towards P, P at distance s0) when R = s0 / (1 − n·m), which counts only if
// the touching point is inside edge j (otherwise one of its vertices limits R first).
double inscribed_radius(const Polygon& poly, std::size_t i, const Vec2& P, const Vec2& n) {
  const std::size_t m = poly.size();
  double R = INFINITY;
  for (std::size_t j = 0; j < m; ++j) {
    const Vec2 q = poly[j] - P;
    const double qn = q.dot(n);
    if (qn > 0.0) R = std::min(R, q.squaredNorm() / (2.0 * qn));  // edge i's own ends: qn ≈ 0
  }
  for (std::size_t j = 0; j < m; ++j) {
    if (j == i) continue;
    const Vec2 A = poly[j], e = poly[(j + 1) % m] - A;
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

  // The "contour points" of ODEC are the edge midpoints: candidates and coverage alike.
  std::vector<Vec2> point(m), normal(m);
  std::vector<double> radius(m);
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 e = contour[(i + 1) % m] - contour[i];
    // A zero-length edge has no normal: its "circle" would sit on the boundary.
    if (!(e.squaredNorm() > 0.0))
      throw std::invalid_argument(fmt::format(
          "ODEC: vertices {} and {} of the contour coincide at ({}, {}) (zero-length edge; a closed contour "
          "must not repeat its first vertex)", i, (i + 1) % m, contour[i].x(), contour[i].y()));
    point[i] = contour[i] + 0.5 * e;
    normal[i] = Vec2(-e.y(), e.x()).normalized();  // left of travel = interior for CCW
    radius[i] = inscribed_radius(contour, i, point[i], normal[i]);
  }

  // Contour points each candidate circle would mark as covered, as bit masks.
  const std::size_t words = (m + 63) / 64;
  const double band = p.d_min * r0, r_floor = p.r_min * r0;
  std::vector<std::uint64_t> reach(m * words, 0);
  for (std::size_t i = 0; i < m; ++i) {
    if (radius[i] < r_floor) continue;  // never a candidate
    const Vec2 c = point[i] + radius[i] * normal[i];
    const double r2 = (radius[i] + band) * (radius[i] + band);
    for (std::size_t j = 0; j < m; ++j)
      if (j == i || (point[j] - c).squaredNorm() <= r2) reach[i * words + j / 64] |= std::uint64_t{1} << (j % 64);
  }
  // Seeded order among exact ties (every point of a disc has the same circle).
  std::vector<std::uint64_t> tie(m);
  std::mt19937_64 rng(p.seed);
  for (auto& t : tie) t = rng();

  std::vector<std::uint64_t> covered(words, 0);
  std::size_t n_uncovered = m;
  std::vector<Circle> circles;
  while (static_cast<double>(n_uncovered) > p.p_max * static_cast<double>(m)) {
    std::size_t best = m;
    int best_gain = 0;
    for (std::size_t i = 0; i < m; ++i) {
      if (radius[i] < r_floor || (covered[i / 64] >> (i % 64)) & 1u) continue;
      int gain = 0;
      for (std::size_t w = 0; w < words; ++w) gain += __builtin_popcountll(reach[i * words + w] & ~covered[w]);
      if (gain > best_gain || (gain == best_gain && best < m &&
                               (radius[i] > radius[best] || (radius[i] == radius[best] && tie[i] < tie[best])))) {
        best = i;
        best_gain = gain;
      }
    }
    if (best == m) break;  // every uncovered point is below r_min
    circles.push_back({point[best] + radius[best] * normal[best], radius[best]});
    for (std::size_t w = 0; w < words; ++w) covered[w] |= reach[best * words + w];
    n_uncovered = m;
    for (std::size_t w = 0; w < words; ++w) n_uncovered -= __builtin_popcountll(covered[w]);
  }
  if (circles.empty())
    throw std::invalid_argument(fmt::format(
        "ODEC: no circle larger than r_min = {} r0 fits in the contour; lower r_min", p.r_min));
  // Every circle is tangent inside the contour by construction; check it, so that a
  // degenerate contour can never yield circles sticking out of the grain.
  for (std::size_t k = 0; k < circles.size(); ++k) {
    const double gap = polygon_distance(contour, circles[k].c).signed_inside() - circles[k].r;
    if (gap < -1e-9 * r0)
      throw std::runtime_error(fmt::format(
          "ODEC: circle {} (centre ({}, {}), r = {}) leaves the contour by {} r0; the contour is degenerate", k,
          circles[k].c.x(), circles[k].c.y(), circles[k].r, -gap / r0));
  }
  return circles;
}

}  // namespace fdem
