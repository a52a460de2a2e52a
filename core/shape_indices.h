#pragma once
// The classic 2D shape indices of a grain outline (docs/method.md §2.4): aspect ratio,
// circularity, solidity, Wadell roundness, sphericity. Every function takes a simple
// polygon of either orientation (simplicity is the caller's: generated and traced
// outlines are simple) and throws std::invalid_argument for fewer than 3 vertices, a
// vertex that is not finite, or zero area.
#include "core/circle.h"
#include "core/polygon.h"

#include <cmath>
#include <string>
#include <vector>

namespace fdem {

// The sum of the edge lengths, the closing edge included.
double polygon_perimeter(const Polygon& poly);

// sqrt(λ_max/λ_min) of the second moment of area about the centroid: the a/b of an
// ellipse, 1 for a square or any shape with 3- or 4-fold symmetry. >= 1.
double principal_aspect_ratio(const Polygon& poly);

// The caliper (Feret) diameters: the widest and the narrowest extent over all
// directions, by rotating calipers over the convex hull.
struct FeretDiameters {
  double max = 0.0, min = 0.0;
};
FeretDiameters feret_diameters(const Polygon& poly);

// 4πA/P²: 1 for a circle, π/4 for a square.
double circularity(const Polygon& poly);

// A over the area of the convex hull: 1 for a convex outline.
double solidity(const Polygon& poly);

// The largest circle inside the polygon: its centre maximises the distance to the
// boundary over the interior, found by the quadtree search of the pole of
// inaccessibility (cells bounded by their centre's distance + half-diagonal, refined
// best first) to within `tolerance` × the larger side of the bounding box.
Circle largest_inscribed_circle(const Polygon& poly, double tolerance = 1e-4);

// The radius of the largest inscribed circle over that of the smallest enclosing one
// (CGAL::Min_circle_2): 1 for a circle, 1/√2 for a square.
double sphericity(const Polygon& poly);

// Wadell roundness, a discrete variant of Zheng & Hryciw (2015) (docs/method.md §2.4):
// the outline is resampled at `points` points equally spaced in arc length, smoothed by
// a periodic Gaussian of width σ = `smoothing` × the perimeter, and its curvature taken at
// each point from the circle through it and its two neighbours. A corner is a run of at
// least `min_corner_points` consecutive points whose curvature exceeds 1/R_in, R_in the
// radius of the largest inscribed circle; its radius is its length over the angle it
// turns through (the radius of the circular arc that does the same). Roundness = mean
// corner radius / R_in; 1 when there is no corner, as for a circle. A corner must also
// turn through `min_corner_turn`, so that the ripples of a near-circle are none. The
// smoothing widens a corner: an arc of radius ρ reads up to σ larger (σ the Gaussian's
// width), a sharp corner about 2σ.
struct RoundnessOptions {
  int points = 360;
  double smoothing = 0.005;
  int min_corner_points = 3;
  double min_corner_turn = M_PI / 12;
};
struct Roundness {
  double roundness = 1.0;
  int corners = 0;
  double inscribed_radius = 0.0;
};
Roundness wadell_roundness(const Polygon& poly, const RoundnessOptions& opt = {});

// The outline resampled at points equally spaced in arc length, sigma/2 apart (at least
// 16), and smoothed by a periodic Gaussian of standard deviation `sigma` (a length),
// counter-clockwise. For outlines traced from pixels, whose staircase is noise to every
// index: a binary disc of 12 pixels traced at half a pixel had circularity 0.86. Throws
// std::invalid_argument for sigma <= 0.
Polygon smoothed_outline(const Polygon& poly, double sigma);

// Everything above for one grain, the hull and the circles computed once.
struct ShapeIndices {
  double aspect_ratio = 1.0;  // principal_aspect_ratio
  double feret_ratio = 1.0;   // Feret max / Feret min (√2 for a square)
  double circularity = 1.0;
  double solidity = 1.0;
  double roundness = 1.0;
  double sphericity = 1.0;
};
ShapeIndices shape_indices(const Polygon& poly);

// The names of ShapeIndices' fields, in order: the CSV columns and report rows.
const std::vector<std::string>& shape_index_names();
std::vector<double> shape_index_values(const ShapeIndices& s);

}  // namespace fdem
