#pragma once
// The largest rotated copy of a grain contour that fits in a convex Voronoi cell with
// its polar centre on the cell's seed (Mollon & Zhao 2012), keeping a clearance.
#include "fourier_gen/periodic_voronoi.h"

namespace fdem {

struct GrainFit {
  double alpha = 0.0;  // rotation of the contour (rad)
  double scale = 0.0;  // largest r0 that fits (same length unit as the cell)
};

// Largest s with every vertex of seed + s·R(alpha)·u_i at distance >= clearance·s inside
// every side of `cell` (the cell and its shrunk copy are convex, so vertices inside
// means the whole polygon inside). `unit_contour` is the contour for r0 = 1 about its
// polar centre. For a given alpha the bound is closed-form; alpha is searched on
// `n_angles` equally spaced values, then refined by golden-section search around the
// best one.
GrainFit fit_grain_in_cell(const Polygon& unit_contour, const VoronoiCell& cell, double clearance,
                           int n_angles = 48);

// The bound above for one alpha (exposed for tests).
double max_scale_at_angle(const Polygon& unit_contour, const VoronoiCell& cell, double clearance,
                          double alpha);

}  // namespace fdem
