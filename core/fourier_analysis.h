#pragma once
// Fourier analysis of a closed contour, the inverse of grain_contour (docs/method.md
// §2.3): resample r(θ) by ray intersection at N angles about an origin, then
// A_n = (2/N) Σ r_i cos nθ_i, B_n = (2/N) Σ r_i sin nθ_i, r0 = (1/N) Σ r_i,
// D_n = sqrt(A_n² + B_n²)/r0 and δ_n = atan2(B_n, A_n).
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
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

// Area enclosed by that outer envelope, r_far(θ) about `origin`, exactly: between two
// consecutive vertex directions one edge is the farthest, and the envelope there is a
// triangle. Equal to the polygon's area when the polygon is star-shaped about `origin`,
// larger by the pockets the envelope closes over otherwise; +infinity if a ray misses
// the polygon (origin outside it). O(m²) for m vertices.
double envelope_area(const Polygon& contour, const Vec2& origin);

// No centre gives the contour a polar radius r(θ): no interior point sees all of it
// (neither the centroid nor the kernel's centre below has an envelope within
// kMaxEnvelopeExcess of the contour). `edges` (vertex k to k+1 of the contour as given)
// are two or three edges whose inner sides alone have no common interior point: where
// the contour fails to be star-shaped.
struct NotStarShaped : std::invalid_argument {
  NotStarShaped(const std::string& what, std::vector<std::size_t> edges);
  std::vector<std::size_t> edges;
};

// Below this many times the contour's size (largest vertex distance from the centroid) a
// point's clearance from the edges' lines counts as zero: round-off of the coordinates.
constexpr double kKernelTolerance = 1e-9;

// An envelope whose area exceeds the contour's by at most this fraction still counts as
// the contour's r(θ). A traced outline (fourier_gen analyze --image) is a staircase of
// pixel steps: on a flank that runs nearly along the rays, some steps face away from
// every interior point, so the outlines of D3 = 0.25 grains of r0 = 45 px mostly have no
// kernel, or one without their centroid, while the pockets their envelope about the
// centroid closes are at most 0.05 % of their area (0.002 % to 0.05 % measured; the
// fraction grows as 1/r0 in pixels).
constexpr double kMaxEnvelopeExcess = 5e-3;

// The centre a contour's descriptor is measured from, the first of:
//  1. the area centroid, if its envelope is the contour (within kMaxEnvelopeExcess):
//     then D_1 ≈ 0, the form of generated grains, and the result is that of the
//     centroid-only analysis this replaces;
//  2. the point of the contour's kernel farthest from its edges' lines
//     (polygon_kernel_centre), if its clearance exceeds kKernelTolerance: a boomerang or
//     a thin L, whose centroid lies outside, still has its exact r(θ);
//  3. that point of the linear program when the kernel has no interior, if it lies
//     inside the contour and its envelope is within kMaxEnvelopeExcess (a kernel reduced
//     to a segment inside the contour, or the traced outline of a boomerang).
// Either orientation. Throws NotStarShaped otherwise (a C or a hook).
Vec2 descriptor_centre(const Polygon& contour);

// The message of NotStarShaped for those edges of `contour`, each vertex named by `name`
// (default: "vertex K (x, y)", K from 0), so that a reader can name its file's lines.
std::string not_star_shaped_message(const Polygon& contour, const std::vector<std::size_t>& edges,
                                    const std::function<std::string(std::size_t)>& name = {});

// Analysis about descriptor_centre(contour): the form used for measured grains and by
// `fourier_gen analyze`. Throws NotStarShaped as descriptor_centre.
ContourAnalysis analyze_contour(const Polygon& contour, int n_angles = 128, int n_max = 64);

}  // namespace fdem
