#pragma once
// The kernel of a simple polygon: the points that see all of it (the segment from such a
// point to any boundary point stays inside), i.e. the intersection of the inner
// half-planes of its edges. A polar radius r(θ), and so a Fourier descriptor, exists
// about exactly these points: the polygon is star-shaped about them.
#include <cstddef>
#include <vector>

#include "core/polygon.h"

namespace fdem {

// Signed distance of x from the line through edge k (vertex k to vertex k+1) of a
// counter-clockwise polygon: > 0 on the inner side. The edge must have non-zero length.
double edge_inner_distance(const Polygon& ccw, std::size_t k, const Vec2& x);

// The smallest edge_inner_distance of x over the edges (zero-length edges, which bound
// nothing, skipped): >= 0 if and only if x is in the kernel (> 0: in its interior).
double kernel_clearance(const Polygon& ccw, const Vec2& x);

struct KernelCentre {
  // The point whose smallest distance to the edges' lines is largest (the centre of the
  // largest disc inside every inner half-plane). Inside the kernel when clearance > 0.
  Vec2 point{0.0, 0.0};
  // That smallest distance. <= 0: the kernel has no interior (no interior point sees the
  // whole polygon); < 0: it is empty.
  double clearance = 0.0;
  // The edges that bound the optimum (at most three: the linear program's basis). When
  // clearance <= 0 the inner sides of these edges alone already have no common interior
  // point: where the polygon fails to be star-shaped.
  std::vector<std::size_t> limiting_edges;
};

// Maximises t subject to edge_inner_distance(ccw, k, x) >= t for every edge k, a linear
// program in (x, y, t) solved by CGAL's exact solver (CGAL/QP_functions.h) on the
// double-precision normals and offsets (zero-length edges skipped). Throws
// std::invalid_argument for fewer than 3 vertices or a clockwise polygon.
KernelCentre polygon_kernel_centre(const Polygon& ccw);

}  // namespace fdem
