#include "core/polygon_kernel.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdem {

namespace {

// Unit inner normal of edge k of a counter-clockwise polygon (left of travel); zero for
// a zero-length edge, which bounds nothing.
Vec2 inner_normal(const Polygon& p, std::size_t k) {
  const Vec2 e = p[(k + 1) % p.size()] - p[k];
  const double len = e.norm();
  return len > 0.0 ? Vec2(-e.y(), e.x()) / len : Vec2(0.0, 0.0);
}

}  // namespace

double edge_inner_distance(const Polygon& ccw, std::size_t k, const Vec2& x) {
  const Vec2 n = inner_normal(ccw, k);
  if (n.isZero())
    throw std::invalid_argument(fmt::format("polygon kernel: edge {} (vertex {} to {}) has zero length", k, k,
                                            (k + 1) % ccw.size()));
  return n.dot(x - ccw[k]);
}

double kernel_clearance(const Polygon& ccw, const Vec2& x) {
  double d = INFINITY;
  for (std::size_t k = 0; k < ccw.size(); ++k) {
    const Vec2 n = inner_normal(ccw, k);
    if (!n.isZero()) d = std::min(d, n.dot(x - ccw[k]));
  }
  return d;
}

KernelCentre polygon_kernel_centre(const Polygon& ccw) {
  const std::size_t m = ccw.size();
  if (m < 3) throw std::invalid_argument(fmt::format("polygon kernel: {} vertices, need >= 3", m));
  // The orientation by the shoelace sum here: this library is linked after fdem_core
  // (core/CMakeLists.txt), so it calls nothing of it.
  Vec2 c(0.0, 0.0);
  double twice_area = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2 &a = ccw[k], &b = ccw[(k + 1) % m];
    twice_area += a.x() * b.y() - a.y() * b.x();
    c += a / static_cast<double>(m);
  }
  if (!(twice_area > 0.0)) throw std::invalid_argument("polygon kernel: the polygon must be counter-clockwise");
  // The program is posed about the vertices' mean in units of the polygon's size, so that
  // its numbers are of order one whatever the unit of the contour (the solver is exact,
  // but its answer is turned back into doubles).
  double size = 0.0;
  for (const Vec2& v : ccw) size = std::max(size, (v - c).norm());
  // Variables 0, 1: the point (x, y); 2: t. Row k: −n_k·(x, y) + t <= −n_k·(a_k − c)/size.
  CGAL::Quadratic_program<double> lp(CGAL::SMALLER, false, 0.0, false, 0.0);
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2 n = inner_normal(ccw, k), a = (ccw[k] - c) / size;
    const int row = static_cast<int>(k);
    if (n.isZero()) {  // 0 <= 0: keeps row k the constraint of edge k
      lp.set_b(row, 0.0);
      continue;
    }
    lp.set_a(0, row, -n.x());
    lp.set_a(1, row, -n.y());
    lp.set_a(2, row, 1.0);
    lp.set_b(row, -n.dot(a));
  }
  lp.set_c(2, -1.0);  // minimise −t
  const CGAL::Quadratic_program_solution<CGAL::Gmpzf> s = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  // A closed polygon's normals surround the origin, so t is bounded and the program,
  // always feasible (t as low as needed), has an optimum.
  if (!s.is_optimal()) throw std::logic_error("polygon kernel: the linear program has no optimum");
  auto v = s.variable_values_begin();
  KernelCentre out;
  const double x = CGAL::to_double(*v), y = CGAL::to_double(*(v + 1)), t = CGAL::to_double(*(v + 2));
  out.point = c + size * Vec2(x, y);
  out.clearance = size * t;
  std::size_t k = 0;
  for (auto l = s.optimality_certificate_numerators_begin(); l != s.optimality_certificate_numerators_end(); ++l, ++k)
    if (!CGAL::is_zero(*l)) out.limiting_edges.push_back(k);
  return out;
}

}  // namespace fdem
