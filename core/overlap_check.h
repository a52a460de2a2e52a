#pragma once
// Exact overlap test of polygons in a periodic box, images included, and the overlaps
// of circles of different grains (core/packing_validation.h: `fourier_gen check` and
// fdem/insert). Needs CGAL (exact kernel) in the .cpp only; see core/CMakeLists.txt.
#include "core/polygon.h"

#include <vector>

namespace fdem {

// Polygon b translated by (kx·Lx, ky·Ly) shares at least one point with polygon a
// (touching counts). kx, ky refer to the polygons' coordinates as given.
struct Overlap {
  int a = 0, b = 0;
  int kx = 0, ky = 0;
};

// All overlapping pairs (a < b, or a == b with a non-zero image of itself). Candidates
// come from bounding circles; each candidate pair is decided with CGAL's exact
// kernel: exact segment-intersection predicates on the edges (the image translation is
// added exactly, not rounded), and an exact point-in-polygon test for containment.
// The polygons must be simple. Result sorted by (a, b, kx, ky).
std::vector<Overlap> find_overlaps(const std::vector<Polygon>& polygons, double Lx, double Ly);

}  // namespace fdem

namespace fdem {

// Overlaps between circles of different grains (minimum image; the box must be larger
// than twice the largest circle diameter). The contours are the grains' true shape,
// but LIGGGHTS sees the circles: any overlap here is an initial contact force.
struct CircleOverlaps {
  int pairs = 0;          // overlapping circle pairs of different grains
  double max_depth = 0;   // largest r1 + r2 − distance (m)
  int deepest_a = -1, deepest_b = -1;  // the grains of that pair, a < b (-1: no overlap)
};
CircleOverlaps circle_overlaps(const std::vector<std::vector<Vec2>>& centres,
                               const std::vector<std::vector<double>>& radii, double Lx, double Ly);

}  // namespace fdem
