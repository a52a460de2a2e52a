#pragma once
// Fourier analysis of a closed contour, the inverse of grain_contour (docs/method.md
// §2.3): resample r(θ) by ray intersection at N angles about an origin, then
// A_n = (2/N) Σ r_i cos nθ_i, B_n = (2/N) Σ r_i sin nθ_i, r0 = (1/N) Σ r_i,
// D_n = sqrt(A_n² + B_n²)/r0 and δ_n = atan2(B_n, A_n).
#include <vector>

#include "core/fourier_contour.h"
#include "core/polygon.h"

namespace fdem {

struct ContourAnalysis {
  Vec2 origin{0.0, 0.0};  // the point the radii are measured from
  double r0 = 0.0;        // mean radius
  GrainShape shape;       // D_n (n = 0..n_max, D_0 = 1) and phases δ_n
};

// Radii about `origin` at θ_i = 2π i/N: the farthest crossing of each ray with the
// polygon, so a contour that is not star-shaped about `origin` gives its outer envelope.
// Throws std::invalid_argument if a ray misses the polygon (origin outside it).
std::vector<double> polar_radii(const Polygon& contour, const Vec2& origin, int n_angles);

// Analysis about a given origin; n_max <= n_angles/2.
ContourAnalysis analyze_contour_about(const Polygon& contour, const Vec2& origin,
                                      int n_angles = 128, int n_max = 64);

// Analysis about the contour's area centroid (makes D_1 ≈ 0): the form used for
// measured grains and by `fourier_gen analyze`.
ContourAnalysis analyze_contour(const Polygon& contour, int n_angles = 128, int n_max = 64);

}  // namespace fdem
