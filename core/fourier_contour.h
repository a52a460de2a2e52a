#pragma once
// Grain contour from a spectrum and phases (docs/method.md §2.1):
//   r(θ) = r0 [1 + Σ_{n≥1} D_n cos(nθ − δ_n)].
#include "core/fourier_spectrum.h"
#include "core/polygon.h"

#include <cstdint>
#include <random>
#include <vector>

namespace fdem {

struct GrainShape {
  Spectrum spectrum;
  std::vector<double> phase;  // δ_n, same length as spectrum.D (δ_0 unused)
};

// Phases δ_n uniform in [−π, π] drawn from `rng` (one draw per mode n = 1..n_max,
// whatever D_n is, so the phase of mode n does not depend on other modes).
GrainShape random_grain_shape(const Spectrum& s, std::mt19937_64& rng);

// Normalised polar radius r(θ)/r0.
double normalised_radius(const GrainShape& g, double theta);

// Smallest r(θ)/r0 on a fine grid (`samples` points), and where it is.
struct RadiusMinimum {
  double value;
  double theta;
};
RadiusMinimum min_normalised_radius(const GrainShape& g, int samples = 4096);

// N contour points at θ_i = 2π i/N, scaled by r0, counter-clockwise, about the polar
// centre (NOT re-centred). Throws std::invalid_argument naming the value and angle if
// r(θ) <= 0 anywhere on the fine grid (the polygon is then simple: star-shaped).
Polygon grain_contour_polar(const GrainShape& g, double r0, int n_points = 128);

// Same, translated so that the origin is the area centroid (the form written to files).
Polygon grain_contour(const GrainShape& g, double r0, int n_points = 128);

}  // namespace fdem
