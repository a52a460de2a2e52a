#include "core/convex_hull.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Min_circle_2.h>
#include <CGAL/Min_circle_2_traits_2.h>
#include <CGAL/Random.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_2.h>

#include <cmath>
#include <iterator>
#include <stdexcept>

namespace fdem {

Polygon convex_hull(const std::vector<Vec2>& points) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_2> in, out;
  in.reserve(points.size());
  for (const Vec2& p : points) in.emplace_back(p.x(), p.y());
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  Polygon hull;
  hull.reserve(out.size());
  for (const K::Point_2& p : out) hull.emplace_back(p.x(), p.y());
  return hull;
}

Circle smallest_enclosing_circle(const std::vector<Vec2>& points) {
  if (points.empty()) throw std::invalid_argument("smallest_enclosing_circle: no points");
  // The circle is built through 2 or 3 of the points, so doubles give it to round-off;
  // an exact number type would cost time on every grain of a packing for nothing.
  using K = CGAL::Simple_cartesian<double>;
  std::vector<K::Point_2> in;
  in.reserve(points.size());
  for (const Vec2& p : points) in.emplace_back(p.x(), p.y());
  // Shuffled (the expected linear time needs a random order) with a fixed seed, so that
  // the same points give the same circle to the last bit.
  CGAL::Random shuffle(1);
  CGAL::Min_circle_2<CGAL::Min_circle_2_traits_2<K>> mc(in.begin(), in.end(), true, shuffle);
  const auto& c = mc.circle();
  return {Vec2(c.center().x(), c.center().y()), std::sqrt(c.squared_radius())};
}

}  // namespace fdem
