#pragma once
// Convex hull and smallest enclosing circle of a point set, by CGAL. Compiled into
// fdem_core_exact (core/CMakeLists.txt) so that CGAL's rounding-mode flags stay off
// the rest of the core; nothing here calls fdem_core.
#include "core/circle.h"
#include "core/polygon.h"

#include <vector>

namespace fdem {

// Counter-clockwise hull vertices, collinear points left out (CGAL::convex_hull_2 with
// exact predicates). Fewer than 3 vertices for collinear input.
Polygon convex_hull(const std::vector<Vec2>& points);

// The smallest circle holding every point (CGAL::Min_circle_2, Welzl's randomised
// algorithm, in double precision: the circle is built through 2 or 3 of the points).
// Throws std::invalid_argument for no points.
Circle smallest_enclosing_circle(const std::vector<Vec2>& points);

}  // namespace fdem
