// Quality of an ODEC cluster against its contour.
//  Areas: horizontal scanlines spaced res.scanline·r0 (midpoint rule in y); on each line
//  the polygon's interior intervals (edge crossings) and the union of the circles'
//  chords are exact, so only the y-integration is discretised (error O(h²)).
//  Distances: the union boundary is computed exactly as arcs (each circle minus the
//  angular intervals covered by the others); the contour is sampled every
//  res.sample·r0 and its distance to the arcs is exact; the arcs are sampled at the
//  same spacing and their distance to the contour polyline is exact. Sampling
//  underestimates a supremum by at most res.sample/2 · r0.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fourier_gen/odec.h"

namespace fdem {

namespace {

struct Interval {
  double a, b;
};

double total_length(const std::vector<Interval>& v) {
  double s = 0.0;
  for (const Interval& i : v) s += i.b - i.a;
  return s;
}

// Both lists sorted and disjoint.
double overlap_length(const std::vector<Interval>& u, const std::vector<Interval>& v) {
  double s = 0.0;
  std::size_t i = 0, j = 0;
  while (i < u.size() && j < v.size()) {
    const double lo = std::max(u[i].a, v[j].a), hi = std::min(u[i].b, v[j].b);
    if (hi > lo) s += hi - lo;
    (u[i].b < v[j].b) ? ++i : ++j;
  }
  return s;
}

struct Arc {
  Vec2 c;
  double r, a0, a1;  // counter-clockwise from a0 to a1, a1 > a0
  Vec2 e0, e1;       // its ends, at a0 and a1
};

Arc arc_of(const Circle& c, double a0, double a1) {
  return {c.c, c.r, a0, a1, c.c + c.r * Vec2(std::cos(a0), std::sin(a0)),
          c.c + c.r * Vec2(std::cos(a1), std::sin(a1))};
}

double wrap_angle(double a) {  // into [0, 2π)
  a = std::fmod(a, 2.0 * M_PI);
  return a < 0.0 ? a + 2.0 * M_PI : a;
}

// Boundary of the union: for each circle, the complement of the angular intervals that
// the other circles cover.
std::vector<Arc> union_boundary(const std::vector<Circle>& cs) {
  std::vector<Arc> arcs;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    std::vector<Interval> cov;
    bool swallowed = false;
    for (std::size_t j = 0; j < cs.size() && !swallowed; ++j) {
      if (j == i) continue;
      const Vec2 d = cs[j].c - cs[i].c;
      const double dist = d.norm(), ri = cs[i].r, rj = cs[j].r;
      // Identical circles: the lower index keeps the boundary.
      if (dist + ri < rj || (dist + ri == rj && j < i)) swallowed = true;
      if (swallowed || dist >= ri + rj || dist + rj <= ri) continue;
      const double beta = std::acos(std::clamp((ri * ri + dist * dist - rj * rj) / (2 * ri * dist), -1.0, 1.0));
      const double phi = wrap_angle(std::atan2(d.y(), d.x()));
      const double lo = phi - beta, hi = phi + beta;
      if (lo < 0.0) {
        cov.push_back({lo + 2 * M_PI, 2 * M_PI});
        cov.push_back({0.0, hi});
      } else if (hi > 2 * M_PI) {
        cov.push_back({lo, 2 * M_PI});
        cov.push_back({0.0, hi - 2 * M_PI});
      } else {
        cov.push_back({lo, hi});
      }
    }
    if (swallowed) continue;
    std::sort(cov.begin(), cov.end(), [](const Interval& x, const Interval& y) { return x.a < y.a; });
    double at = 0.0;
    for (const Interval& iv : cov) {
      if (iv.a > at) arcs.push_back(arc_of(cs[i], at, iv.a));
      at = std::max(at, iv.b);
    }
    if (at < 2 * M_PI) arcs.push_back(arc_of(cs[i], at, 2 * M_PI));
  }
  return arcs;
}

double distance_to_arc(const Vec2& x, const Arc& arc) {
  const Vec2 d = x - arc.c;
  const double rho = d.norm();
  if (rho > 0.0) {
    const double t = wrap_angle(std::atan2(d.y(), d.x()));
    if (t >= arc.a0 && t <= arc.a1) return std::abs(rho - arc.r);
  }
  return std::min((x - arc.e0).norm(), (x - arc.e1).norm());
}

// A point's distance to an arc is at least its distance to the arc's circle, |ρ − r|, up
// to the round-off of the arc's ends (a few ulps of r): an arc whose circle is farther
// than this slack beyond a distance already found cannot be nearer.
constexpr double kCircleBoundSlack = 1e-12;

// Edge crossings of the contour with the scanlines y_l = ylo + (l + ½)·dy, bucketed by
// line in CSR layout (line l's x values are xs[first[l] .. first[l+1])), so that each
// line sees only its own crossings instead of every edge.
struct ScanlineCrossings {
  std::vector<int> first;
  std::vector<double> xs;
};

ScanlineCrossings scanline_crossings(const Polygon& contour, double ylo, double dy, int lines) {
  const std::size_t m = contour.size();
  ScanlineCrossings sc;
  sc.first.assign(lines + 1, 0);
  auto line_range = [&](const Vec2& a, const Vec2& b) {
    // Lines l with y_l in [min(ya,yb), max(ya,yb)): half-open, so a vertex counts once.
    const double y0 = std::min(a.y(), b.y()), y1 = std::max(a.y(), b.y());
    const int l0 = std::max(0, static_cast<int>(std::ceil((y0 - ylo) / dy - 0.5)));
    const int l1 = std::min(lines, static_cast<int>(std::ceil((y1 - ylo) / dy - 0.5)));
    return std::pair<int, int>(l0, l1);
  };
  for (std::size_t j = 0, k = m - 1; j < m; k = j++) {
    const auto [l0, l1] = line_range(contour[k], contour[j]);
    for (int l = l0; l < l1; ++l) ++sc.first[l + 1];
  }
  for (int l = 0; l < lines; ++l) sc.first[l + 1] += sc.first[l];
  sc.xs.resize(sc.first[lines]);
  std::vector<int> fill(sc.first.begin(), sc.first.end() - 1);
  for (std::size_t j = 0, k = m - 1; j < m; k = j++) {
    const Vec2 &a = contour[k], &b = contour[j];
    const auto [l0, l1] = line_range(a, b);
    for (int l = l0; l < l1; ++l) {
      const double y = ylo + (l + 0.5) * dy;
      sc.xs[fill[l]++] = a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    }
  }
  return sc;
}

// The union of the circles' chords on the line at height y, as sorted disjoint intervals
// (into `merged`; `chords` is scratch space, both reused from line to line).
void circle_chords_union(const std::vector<Circle>& circles, double y, std::vector<Interval>& chords,
                         std::vector<Interval>& merged) {
  chords.clear();
  for (const Circle& c : circles) {
    const double dyc = y - c.c.y();
    if (std::abs(dyc) < c.r) {
      const double w = std::sqrt(c.r * c.r - dyc * dyc);
      chords.push_back({c.c.x() - w, c.c.x() + w});
    }
  }
  std::sort(chords.begin(), chords.end(), [](const Interval& x, const Interval& y) { return x.a < y.a; });
  merged.clear();
  for (const Interval& iv : chords) {
    if (!merged.empty() && iv.a <= merged.back().b) merged.back().b = std::max(merged.back().b, iv.b);
    else merged.push_back(iv);
  }
}

struct AreaFractions {
  double coverage;      // area(union ∩ polygon) / area(polygon)
  double outside_area;  // area(union \ polygon) / area(polygon)
};

// Areas by horizontal scanlines about h apart (midpoint rule in y): on each line the
// polygon's interior intervals and the union of the chords are exact, so only the
// y-integration is discretised.
AreaFractions scanline_areas(const Polygon& contour, const std::vector<Circle>& circles, double h) {
  double ylo = INFINITY, yhi = -INFINITY;
  for (const Vec2& p : contour) ylo = std::min(ylo, p.y()), yhi = std::max(yhi, p.y());
  for (const Circle& c : circles) ylo = std::min(ylo, c.c.y() - c.r), yhi = std::max(yhi, c.c.y() + c.r);
  const int lines = std::max(1, static_cast<int>(std::ceil((yhi - ylo) / h)));
  const double dy = (yhi - ylo) / lines;
  ScanlineCrossings sc = scanline_crossings(contour, ylo, dy, lines);
  std::vector<Interval> poly_iv, chords, merged;
  double a_poly = 0.0, a_both = 0.0, a_union = 0.0;
  for (int l = 0; l < lines; ++l) {
    const double y = ylo + (l + 0.5) * dy;
    std::sort(sc.xs.begin() + sc.first[l], sc.xs.begin() + sc.first[l + 1]);
    poly_iv.clear();
    for (int k = sc.first[l]; k + 1 < sc.first[l + 1]; k += 2) poly_iv.push_back({sc.xs[k], sc.xs[k + 1]});
    circle_chords_union(circles, y, chords, merged);
    a_poly += total_length(poly_iv);
    a_union += total_length(merged);
    a_both += overlap_length(poly_iv, merged);
  }
  return {a_both / a_poly, (a_union - a_both) / a_poly};
}

// Largest distance from the contour, sampled about `step` apart along each edge, to the
// union boundary (the distance of each sample to the arcs is exact). The supremum is the
// one of every sample's distance to every arc; what cannot change it is skipped: a sample
// stops once it is nearer than the supremum so far, and an arc whose circle is no nearer
// than the nearest arc so far is passed over (kCircleBoundSlack). Each sample starts with
// the arc nearest the sample before, which is usually its own nearest.
double contour_to_arcs(const Polygon& contour, const std::vector<Arc>& arcs, double step) {
  if (arcs.empty()) return INFINITY;  // no boundary to be near (a union always has one)
  const std::size_t m = contour.size();
  double sup = 0.0;
  std::size_t hint = 0;
  for (std::size_t j = 0; j < m; ++j) {
    const Vec2 a = contour[j], e = contour[(j + 1) % m] - a;
    const int ns = std::max(1, static_cast<int>(std::ceil(e.norm() / step)));
    for (int s = 0; s < ns; ++s) {
      const Vec2 x = a + (static_cast<double>(s) / ns) * e;
      const std::size_t first = hint;
      double d = distance_to_arc(x, arcs[first]);
      for (std::size_t k = 0; k < arcs.size() && d > sup; ++k) {
        const Arc& arc = arcs[k];
        if (k == first || std::abs((x - arc.c).norm() - arc.r) - kCircleBoundSlack * arc.r >= d) continue;
        const double dk = distance_to_arc(x, arc);
        if (dk < d) d = dk, hint = k;
      }
      sup = std::max(sup, d);
    }
  }
  return sup;
}

// The squared distance from x to the contour polyline (polygon_distance's), or, as soon
// as an edge is within sqrt(stop2) of x, that edge's: the caller then only needs to know
// the distance is no larger. Starts at edge `hint` and leaves there the nearest edge seen.
double squared_distance_to_contour(const Polygon& contour, const Vec2& x, double stop2, std::size_t& hint) {
  const std::size_t m = contour.size();
  double d2 = INFINITY;
  const std::size_t start = hint;
  for (std::size_t n = 0; n < m && d2 > stop2; ++n) {
    const std::size_t j = (start + n) % m;
    const double dj = squared_segment_distance(contour[(j + m - 1) % m], contour[j], x);
    if (dj < d2) d2 = dj, hint = j;
  }
  return d2;
}

struct BoundaryDistances {
  double hausdorff;       // Hausdorff distance between the contour and the union boundary (m)
  double max_protrusion;  // largest distance of a union boundary point outside the contour (m)
};

// Distances between the contour and the exact union boundary (arcs), both sampled about
// `step` apart; sampling underestimates each supremum by at most step/2.
BoundaryDistances boundary_distances(const Polygon& contour, const std::vector<Circle>& circles, double step) {
  const std::vector<Arc> arcs = union_boundary(circles);
  const double h_contour = contour_to_arcs(contour, arcs, step);
  // Arcs to the contour polyline: the same samples give the protrusion, the distance of
  // the samples that lie outside. A sample inside the contour only counts when farther
  // than h_union so far, so its search stops at an edge within h_union (sqrt(h·h) is h in
  // IEEE arithmetic); one outside is measured in full. The same suprema as
  // polygon_distance on every sample.
  double h_union = 0.0, protrusion = 0.0;
  std::size_t hint = 0;
  for (const Arc& arc : arcs) {
    const int ns = std::max(1, static_cast<int>(std::ceil(arc.r * (arc.a1 - arc.a0) / step)));
    for (int s = 0; s <= ns; ++s) {
      const double t = arc.a0 + (arc.a1 - arc.a0) * s / ns;
      const Vec2 y = arc.c + arc.r * Vec2(std::cos(t), std::sin(t));
      const bool inside = polygon_contains(contour, y);
      const double d = std::sqrt(squared_distance_to_contour(contour, y, inside ? h_union * h_union : -1.0, hint));
      h_union = std::max(h_union, d);
      if (!inside) protrusion = std::max(protrusion, d);
    }
  }
  return {std::max(h_contour, h_union), protrusion};
}

}  // namespace

void require_circles_inside(const OdecQuality& q, const std::string& what) {
  if (q.outside_area > kOdecOutsideTolerance || q.max_protrusion > kOdecOutsideTolerance || !std::isfinite(q.outside_area) ||
      !std::isfinite(q.max_protrusion))
    throw std::runtime_error(fmt::format(
        "{}: the ODEC circles leave the contour (outside_area = {:.3g} of the grain area, max_protrusion = {:.3g} r0; "
        "tolerance {:g}); refusing the cluster, nothing written",
        what, q.outside_area, q.max_protrusion, kOdecOutsideTolerance));
}

OdecQuality odec_quality(const Polygon& contour, double r0, const std::vector<Circle>& circles,
                         const QualityResolution& res) {
  if (circles.empty()) throw std::invalid_argument("ODEC quality: no circles");
  if (!(r0 > 0.0) || !(res.scanline > 0.0) || !(res.sample > 0.0))
    throw std::invalid_argument("ODEC quality: r0 and resolutions must be > 0");
  OdecQuality q;
  q.n_circles = static_cast<int>(circles.size());
  const AreaFractions areas = scanline_areas(contour, circles, res.scanline * r0);
  q.coverage = areas.coverage;
  q.outside_area = areas.outside_area;
  const BoundaryDistances dist = boundary_distances(contour, circles, res.sample * r0);
  q.hausdorff = dist.hausdorff / r0;
  q.max_protrusion = dist.max_protrusion / r0;
  return q;
}

double shape_departure(const Polygon& contour, double r0) {
  if (contour.empty() || !(r0 > 0.0)) throw std::invalid_argument("shape departure: empty contour or r0 <= 0");
  double lo = INFINITY, hi = 0.0;
  for (const Vec2& v : contour) lo = std::min(lo, v.norm()), hi = std::max(hi, v.norm());
  return 0.5 * (hi - lo) / r0;
}

double shape_loss(const OdecQuality& q, double departure) {
  return departure < kDiscDeparture ? 0.0 : q.hausdorff / departure;
}

double require_shape_kept(const OdecQuality& q, double departure, const ShapeKeeping& limits, const OdecParams& p,
                          const std::string& what, const std::string& advice) {
  const double loss = shape_loss(q, departure);
  const bool lost = limits.max_shape_loss > 0.0 && loss > limits.max_shape_loss;
  const bool thin = q.coverage < limits.min_coverage;
  if (!lost && !thin) return loss;
  const std::string coverage =
      limits.min_coverage > 0.0
          ? fmt::format("cover {:.3f} of its area{} and are ", q.coverage,
                        thin ? fmt::format(", below --min-coverage {:.2f},", limits.min_coverage) : "")
          : "are ";
  throw std::runtime_error(fmt::format(
      "{} keeps too little of its shape in {} ODEC circle{}: the circles {}{:.3f} r0 from its contour (Hausdorff) "
      "while the grain departs {:.3f} r0 from a disc, a shape loss of {:.2f}{}; lower --d-min (now {:.4g}) or "
      "--r-min (now {:.4g}) for more circles{}",
      what, q.n_circles, q.n_circles == 1 ? "" : "s", coverage, q.hausdorff, departure, loss,
      lost ? fmt::format(" > --max-shape-loss {:.2f}", limits.max_shape_loss) : "", p.d_min, p.r_min,
      advice.empty() ? "" : "; " + advice));
}

}  // namespace fdem
