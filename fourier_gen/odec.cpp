// ODEC clustering. For every contour point P (edge midpoint) the largest circle tangent at P on the
// inner side is computed once (it depends only on the geometry), with the set of contour
// points it would mark as covered. Circles are then taken greedily among the uncovered
// points: the one that covers most still-uncovered points first (set-cover greedy), the
// larger on ties. Measured on D3 = 0.12 grains this needs fewer circles for the same
// area coverage than Packing2D's random order or a largest-first order, and is
// deterministic. A smaller p_max only appends circles (the sequence is the same).
// A concave vertex too sharp for the circles of its two edges (their tangent points lie
// on steep flanks: a 200-lobe star's valleys) gets a candidate of its own, tangent at
// the vertex; elsewhere the candidates, and so the clusters, are the edges' alone.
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

// Radius of the largest circle through the boundary point P with its centre on the inward
// direction n that contains no vertex and crosses no edge other than edges `skip_a` and
// `skip_b`, those P lies on. P is an edge midpoint (n the edge's normal) or a concave
// vertex (n the mean of its edges' normals). Tangency at edge midpoints rather than at
// vertices: a circle tangent at a convex vertex must cross one of the two edges there,
// while one tangent to an edge can lie exactly inside (a regular polygon then gets its
// inscribed circle); at a concave vertex both edges turn away from the circle. Closed
// forms: vertex Q lies on the circle when R = |Q−P|² / (2 (Q−P)·n); the circle touches
// the line of edge j (unit normal m towards P, P at distance s0) when R = s0 / (1 − n·m),
// which counts only if the touching point is inside edge j (otherwise one of its
// vertices limits R first).
double inscribed_radius(const Polygon& poly, const Vec2& P, const Vec2& n, std::size_t skip_a, std::size_t skip_b) {
  const std::size_t m = poly.size();
  double R = INFINITY;
  for (std::size_t j = 0; j < m; ++j) {
    const Vec2 q = poly[j] - P;
    const double qn = q.dot(n);
    if (qn > 0.0) R = std::min(R, q.squaredNorm() / (2.0 * qn));  // P's own edges' ends: qn ≈ 0 or < 0
  }
  for (std::size_t j = 0; j < m; ++j) {
    if (j == skip_a || j == skip_b) continue;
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

// A circle ODEC may place, and the contour points (edge indices) it is placed for: an
// edge candidate is tangent at its edge's midpoint (own_a = own_b = the edge), a vertex
// candidate at the vertex between edges own_a and own_b. It is eligible while one of its
// own points is uncovered.
struct Candidate {
  Circle circle;
  std::size_t own_a = 0, own_b = 0;
};

// True if the contour (counter-clockwise) turns right at vertex v: the interior angle
// there exceeds 180°.
bool concave_vertex(const Polygon& poly, std::size_t v) {
  const std::size_t m = poly.size();
  const Vec2 in = poly[v] - poly[(v + m - 1) % m], out = poly[(v + 1) % m] - poly[v];
  return in.x() * out.y() - in.y() * out.x() < 0.0;
}

// Candidates of the contour: one per edge (index = edge), then one per concave vertex
// whose two edge candidates are both smaller than r_floor while its own is not.
std::vector<Candidate> odec_candidates(const Polygon& contour, const std::vector<Vec2>& point,
                                       const std::vector<Vec2>& normal, double r_floor) {
  const std::size_t m = contour.size();
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < m; ++i) {
    const double R = inscribed_radius(contour, point[i], normal[i], i, i);
    candidates.push_back({{point[i] + R * normal[i], R}, i, i});
  }
  for (std::size_t v = 0; v < m; ++v) {
    const std::size_t before = (v + m - 1) % m;
    if (candidates[before].circle.r >= r_floor || candidates[v].circle.r >= r_floor || !concave_vertex(contour, v))
      continue;
    const Vec2 n = (normal[before] + normal[v]).normalized();
    const double R = inscribed_radius(contour, contour[v], n, before, v);
    if (R >= r_floor) candidates.push_back({{contour[v] + R * n, R}, before, v});
  }
  return candidates;
}

}  // namespace

std::vector<Circle> odec_cluster(const Polygon& contour, double r0, const OdecParams& p) {
  check_odec_params(p);
  if (!(r0 > 0.0)) throw std::invalid_argument(fmt::format("ODEC: r0 = {} must be > 0", r0));
  const std::size_t m = contour.size();
  if (m < 3) throw std::invalid_argument("ODEC: contour has fewer than 3 points");
  if (polygon_properties(contour).area <= 0.0)
    throw std::invalid_argument("ODEC: contour must be counter-clockwise (negative area)");

  // The "contour points" of ODEC are the edge midpoints: what the circles cover.
  std::vector<Vec2> point(m), normal(m);
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 e = contour[(i + 1) % m] - contour[i];
    // A zero-length edge has no normal: its "circle" would sit on the boundary.
    if (!(e.squaredNorm() > 0.0))
      throw std::invalid_argument(fmt::format(
          "ODEC: vertices {} and {} of the contour coincide at ({}, {}) (zero-length edge; a closed contour "
          "must not repeat its first vertex)", i, (i + 1) % m, contour[i].x(), contour[i].y()));
    point[i] = contour[i] + 0.5 * e;
    normal[i] = Vec2(-e.y(), e.x()).normalized();  // left of travel = interior for CCW
  }
  const double band = p.d_min * r0, r_floor = p.r_min * r0;
  const std::vector<Candidate> candidates = odec_candidates(contour, point, normal, r_floor);
  const std::size_t n_candidates = candidates.size();

  // Contour points each candidate circle would mark as covered, as bit masks.
  const std::size_t words = (m + 63) / 64;
  std::vector<std::uint64_t> reach(n_candidates * words, 0);
  for (std::size_t k = 0; k < n_candidates; ++k) {
    const Circle& c = candidates[k].circle;
    if (c.r < r_floor) continue;  // never placed
    const double r2 = (c.r + band) * (c.r + band);
    // An edge candidate's own point is its tangent point: covered even for d_min = 0.
    const bool edge_candidate = k < m;
    for (std::size_t j = 0; j < m; ++j)
      if ((edge_candidate && j == k) || (point[j] - c.c).squaredNorm() <= r2)
        reach[k * words + j / 64] |= std::uint64_t{1} << (j % 64);
  }
  // Seeded order among exact ties (every point of a disc has the same circle).
  std::vector<std::uint64_t> tie(n_candidates);
  std::mt19937_64 rng(p.seed);
  for (auto& t : tie) t = rng();

  std::vector<std::uint64_t> covered(words, 0);
  const auto is_covered = [&](std::size_t j) { return (covered[j / 64] >> (j % 64)) & 1u; };
  std::size_t n_uncovered = m;
  std::vector<Circle> circles;
  while (static_cast<double>(n_uncovered) > p.p_max * static_cast<double>(m)) {
    std::size_t best = n_candidates;
    int best_gain = 0;
    for (std::size_t k = 0; k < n_candidates; ++k) {
      const Candidate& c = candidates[k];
      if (c.circle.r < r_floor || (is_covered(c.own_a) && is_covered(c.own_b))) continue;
      int gain = 0;
      for (std::size_t w = 0; w < words; ++w) gain += __builtin_popcountll(reach[k * words + w] & ~covered[w]);
      const double r = c.circle.r;
      if (gain > best_gain || (gain == best_gain && best < n_candidates &&
                               (r > candidates[best].circle.r || (r == candidates[best].circle.r && tie[k] < tie[best])))) {
        best = k;
        best_gain = gain;
      }
    }
    if (best == n_candidates) break;  // every uncovered point is below r_min
    circles.push_back(candidates[best].circle);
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
