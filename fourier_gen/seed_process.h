#pragma once
// Seed points of the Fourier–Voronoi tessellation (docs/formats.md "Seed process"):
// a hard-core process (random sequential addition) followed by Lloyd relaxation, so
// that cells are nearly equal in size and the grains fitted in them fall in a narrow
// radius range, while positions stay random (no lattice).
#include "core/polygon.h"

#include <random>
#include <vector>

namespace fdem {

// n points in [0,L)², no two closer than min_dist (periodic distance). Throws
// std::invalid_argument naming n, L and min_dist if the disc fraction
// n·π·min_dist²/4 / L² exceeds 0.5 (random sequential addition jams near 0.547).
std::vector<Vec2> hard_core_points(int n, double L, double min_dist, std::mt19937_64& rng);

// `iterations` Lloyd steps: every seed moves to the area centroid of its periodic
// Voronoi cell (wrapped back into [0,L)²).
void lloyd_relax(std::vector<Vec2>& seeds, double L, int iterations);

}  // namespace fdem
