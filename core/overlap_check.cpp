#include "core/overlap_check.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace fdem {

namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;

struct Box {
  double x0, y0, x1, y1;
  bool meets(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
  bool inside(const Box& o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
};

Box box_of(const Vec2& p, const Vec2& q, double pad) {
  return {std::min(p.x(), q.x()) - pad, std::min(p.y(), q.y()) - pad, std::max(p.x(), q.x()) + pad,
          std::max(p.y(), q.y()) + pad};
}

Box box_of(const Polygon& poly, const Vec2& t, double pad) {
  Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const Vec2& v : poly) {
    b.x0 = std::min(b.x0, v.x() + t.x());
    b.y0 = std::min(b.y0, v.y() + t.y());
    b.x1 = std::max(b.x1, v.x() + t.x());
    b.y1 = std::max(b.y1, v.y() + t.y());
  }
  return {b.x0 - pad, b.y0 - pad, b.x1 + pad, b.y1 + pad};
}

// Exact point: v + (kx·Lx, ky·Ly), the sum formed exactly.
EK::Point_2 exact_point(const Vec2& v, double tx, double ty) {
  return {EK::FT(v.x()) + EK::FT(tx), EK::FT(v.y()) + EK::FT(ty)};
}

bool exact_inside(const EK::Point_2& p, const Polygon& poly, double tx, double ty) {
  std::vector<EK::Point_2> pts;
  pts.reserve(poly.size());
  for (const Vec2& v : poly) pts.push_back(exact_point(v, tx, ty));
  return CGAL::bounded_side_2(pts.begin(), pts.end(), p, EK()) != CGAL::ON_UNBOUNDED_SIDE;
}

// Do a and (b + t) share a point? Double-precision boxes only discard candidates, with a
// padding far larger than their rounding; every decision is made in exact arithmetic.
bool polygons_meet(const Polygon& a, const Polygon& b, double tx, double ty, double pad) {
  const Vec2 t(tx, ty), zero(0, 0);
  const Box ba = box_of(a, zero, pad), bb = box_of(b, t, pad);
  if (!ba.meets(bb)) return false;
  const Box common{std::max(ba.x0, bb.x0), std::max(ba.y0, bb.y0), std::min(ba.x1, bb.x1), std::min(ba.y1, bb.y1)};
  std::vector<std::size_t> ea, eb;
  const std::size_t na = a.size(), nb = b.size();
  for (std::size_t i = 0; i < na; ++i)
    if (box_of(a[i], a[(i + 1) % na], pad).meets(common)) ea.push_back(i);
  for (std::size_t j = 0; j < nb; ++j)
    if (box_of(b[j] + t, b[(j + 1) % nb] + t, pad).meets(common)) eb.push_back(j);
  for (std::size_t i : ea) {
    const Box bi = box_of(a[i], a[(i + 1) % na], pad);
    for (std::size_t j : eb) {
      if (!bi.meets(box_of(b[j] + t, b[(j + 1) % nb] + t, pad))) continue;
      const EK::Segment_2 sa(exact_point(a[i], 0, 0), exact_point(a[(i + 1) % na], 0, 0));
      const EK::Segment_2 sb(exact_point(b[j], tx, ty), exact_point(b[(j + 1) % nb], tx, ty));
      if (CGAL::do_intersect(sa, sb)) return true;
    }
  }
  // No boundary crossing: they meet only if one contains the other, which needs its box
  // inside the other's.
  if (bb.inside(box_of(a, zero, 2 * pad)) && exact_inside(exact_point(b[0], tx, ty), a, 0, 0)) return true;
  if (ba.inside(box_of(b, t, 2 * pad)) && exact_inside(exact_point(a[0], 0, 0), b, tx, ty)) return true;
  return false;
}

}  // namespace

std::vector<Overlap> find_overlaps(const std::vector<Polygon>& polygons, double Lx, double Ly) {
  if (!(Lx > 0) || !(Ly > 0)) throw std::invalid_argument(fmt::format("find_overlaps: box {} x {} must be > 0", Lx, Ly));
  const int n = static_cast<int>(polygons.size());
  // Bounding circle (vertex mean, max distance) and the integer shift that wraps it.
  std::vector<Vec2> centre(n);
  std::vector<double> radius(n, 0.0);
  std::vector<int> sx(n), sy(n);
  double rmax = 0.0, extent = std::max(Lx, Ly);
  for (int i = 0; i < n; ++i) {
    if (polygons[i].size() < 3) throw std::invalid_argument(fmt::format("find_overlaps: polygon {} has < 3 vertices", i));
    Vec2 c(0, 0);
    for (const Vec2& v : polygons[i]) c += v;
    c /= static_cast<double>(polygons[i].size());
    for (const Vec2& v : polygons[i]) radius[i] = std::max(radius[i], (v - c).norm());
    sx[i] = static_cast<int>(std::floor(c.x() / Lx));
    sy[i] = static_cast<int>(std::floor(c.y() / Ly));
    centre[i] = {c.x() - sx[i] * Lx, c.y() - sy[i] * Ly};
    rmax = std::max(rmax, radius[i]);
    extent = std::max(extent, std::abs(c.x()) + std::abs(c.y()) + radius[i]);
  }
  const double pad = 1e-12 * extent;
  // Cell list on the wrapped centres; with fewer than 3 bins a side every pair is tried.
  const int bx = std::max(1, static_cast<int>(Lx / (2 * rmax + 4 * pad)));
  const int by = std::max(1, static_cast<int>(Ly / (2 * rmax + 4 * pad)));
  const bool all_pairs = bx < 3 || by < 3;
  std::vector<std::vector<int>> bins(static_cast<std::size_t>(bx) * by);
  auto bin_of = [&](int i) {
    const int ix = std::min(bx - 1, static_cast<int>(centre[i].x() / Lx * bx));
    const int iy = std::min(by - 1, static_cast<int>(centre[i].y() / Ly * by));
    return std::make_pair(ix, iy);
  };
  for (int i = 0; i < n; ++i) {
    const auto [ix, iy] = bin_of(i);
    bins[ix * by + iy].push_back(i);
  }
  const int kmax_x = 1 + static_cast<int>(std::ceil(2 * rmax / Lx));
  const int kmax_y = 1 + static_cast<int>(std::ceil(2 * rmax / Ly));
  std::vector<Overlap> found;
  auto test_pair = [&](int i, int j) {
    // Images of wrapped j around wrapped i, offsets in the wrapped frame.
    for (int kx = -kmax_x; kx <= kmax_x; ++kx)
      for (int ky = -kmax_y; ky <= kmax_y; ++ky) {
        if (i == j && (kx < 0 || (kx == 0 && ky <= 0))) continue;  // itself, and each image pair once
        const Vec2 d = centre[j] + Vec2(kx * Lx, ky * Ly) - centre[i];
        if (d.norm() > radius[i] + radius[j] + 4 * pad) continue;
        // In the polygons' own coordinates, b moves by (kx + sx_i − sx_j, ky + sy_i − sy_j)·L.
        const int ox = kx + sx[i] - sx[j], oy = ky + sy[i] - sy[j];
        if (polygons_meet(polygons[i], polygons[j], ox * Lx, oy * Ly, pad)) found.push_back({i, j, ox, oy});
      }
  };
  if (all_pairs) {
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) test_pair(i, j);
  } else {
    for (int i = 0; i < n; ++i) {
      test_pair(i, i);
      const auto [ix, iy] = bin_of(i);
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int j : bins[((ix + dx + bx) % bx) * by + (iy + dy + by) % by])
            if (j > i) test_pair(i, j);
    }
  }
  std::sort(found.begin(), found.end(), [](const Overlap& p, const Overlap& q) {
    return std::tie(p.a, p.b, p.kx, p.ky) < std::tie(q.a, q.b, q.kx, q.ky);
  });
  return found;
}

}  // namespace fdem

namespace fdem {

CircleOverlaps circle_overlaps(const std::vector<std::vector<Vec2>>& centres,
                               const std::vector<std::vector<double>>& radii, double Lx, double Ly) {
  struct Item { Vec2 c; double r; int grain; };
  std::vector<Item> items;
  double rmax = 0;
  for (std::size_t g = 0; g < centres.size(); ++g)
    for (std::size_t k = 0; k < centres[g].size(); ++k) {
      const Vec2 c(centres[g][k].x() - Lx * std::floor(centres[g][k].x() / Lx),
                   centres[g][k].y() - Ly * std::floor(centres[g][k].y() / Ly));
      items.push_back({c, radii[g][k], static_cast<int>(g)});
      rmax = std::max(rmax, radii[g][k]);
    }
  if (4 * rmax >= std::min(Lx, Ly))
    throw std::invalid_argument(fmt::format("circle_overlaps: box {} x {} too small for circles of radius {}", Lx, Ly, rmax));
  const int bx = std::max(3, static_cast<int>(Lx / (2 * rmax))), by = std::max(3, static_cast<int>(Ly / (2 * rmax)));
  std::vector<std::vector<int>> bins(static_cast<std::size_t>(bx) * by);
  auto bin = [&](const Vec2& c, int& ix, int& iy) {
    ix = std::min(bx - 1, static_cast<int>(c.x() / Lx * bx));
    iy = std::min(by - 1, static_cast<int>(c.y() / Ly * by));
  };
  for (std::size_t i = 0; i < items.size(); ++i) {
    int ix, iy;
    bin(items[i].c, ix, iy);
    bins[ix * by + iy].push_back(static_cast<int>(i));
  }
  CircleOverlaps out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    int ix, iy;
    bin(items[i].c, ix, iy);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int j : bins[((ix + dx + bx) % bx) * by + (iy + dy + by) % by]) {
          if (j <= static_cast<int>(i) || items[j].grain == items[i].grain) continue;
          Vec2 d = items[j].c - items[i].c;
          d.x() -= Lx * std::round(d.x() / Lx);
          d.y() -= Ly * std::round(d.y() / Ly);
          const double depth = items[i].r + items[j].r - d.norm();
          if (depth > 0) {
            ++out.pairs;
            if (depth > out.max_depth) {
              out.max_depth = depth;
              out.deepest_a = std::min(items[i].grain, items[j].grain);
              out.deepest_b = std::max(items[i].grain, items[j].grain);
            }
          }
        }
  }
  return out;
}

}  // namespace fdem
