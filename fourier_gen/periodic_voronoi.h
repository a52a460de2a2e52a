#pragma once
// Voronoi tessellation of the periodic square [0,L)², as the dual of CGAL's 2D periodic
// Delaunay triangulation.
#include "core/polygon.h"

#include <vector>

namespace fdem {

// Half-plane n·(x − seed) <= d with |n| = 1: the side of a cell facing one neighbour
// (the perpendicular bisector of the seed and that neighbour's nearest image).
struct HalfPlane {
  Vec2 n{1, 0};
  double d = 0.0;
};

struct VoronoiCell {
  Vec2 seed{0, 0};                // in [0,L)²
  Polygon polygon;                // CCW Voronoi vertices, unwrapped around the seed
  std::vector<HalfPlane> sides;   // one per Delaunay neighbour; cell = ∩ sides
};

// One cell per seed, same order. Seeds must lie in [0,L)², be distinct, and be numerous
// and spread enough for the triangulation to be a 1-sheeted cover of the torus
// (otherwise std::invalid_argument says so).
std::vector<VoronoiCell> periodic_voronoi(const std::vector<Vec2>& seeds, double L);

}  // namespace fdem
