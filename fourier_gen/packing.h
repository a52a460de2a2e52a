#pragma once
// Fourier–Voronoi packing (Mollon & Zhao 2012; docs/formats.md "How a packing is made"):
// seeds → periodic Voronoi cells → one Fourier grain per cell, polar centre on the seed,
// rotated and scaled to the largest size that fits → domain scaled so that every r0 is
// in [r_min, r_max] → ODEC circles per grain.
#include "core/sample_defaults.h"
#include "core/fourier_contour.h"
#include "core/polygon.h"
#include "core/shape_indices.h"
#include "fourier_gen/odec.h"

#include <cstdint>
#include <vector>

namespace fdem {

struct PackParams {
  int n = 2500;                    // number of grains
  Spectrum spectrum;               // shape spectrum of every grain, unless grain_spectra is given
  // One spectrum per grain (n of them), grain i drawing its phases from grain_spectra[i]:
  // a packing whose grains follow a measured per-grain distribution (pack --match).
  std::vector<Spectrum> grain_spectra;
  // Each grain's D_1, δ_1 set so that its area centroid is its polar centre (pack --match):
  // its spectrum about the centroid, where analyze measures a traced grain, is then the
  // one drawn. With D_1 = 0 the centroid sits ~Σ D_n D_{n+1} r0 off the polar centre, and
  // the spectrum about it moves by that much times the neighbouring modes: remeasured,
  // a drawn row would carry that scatter twice, the image's and the generator's.
  bool polar_centre_at_centroid = false;
  std::uint64_t seed = 1;
  double r_min = 6.0e-3;           // m: every grain's r0 ends in [r_min, r_max]
  double r_max = 7.0e-3;
  double box = 0.0;                // square side L (m); 0 = choose L (smallest fit = r_min)
  double clearance = 0.01;         // gap kept to the cell boundary, × r0
  double hard_core = 0.7;          // min seed distance × sqrt(mean cell area)
  int lloyd_iterations = 50;
  int n_angles = 48;               // orientation scan of the fit
  int n_points = 128;              // contour points
  double redraw_quantile = 0.02;   // grains fitting worse than this quantile get new phases
  int max_redraws = 20;            // ... up to this many times (the best draw is kept)
  double thickness = kDefaultThickness;  // m (quasi-2D, docs/method.md §1)
  double density = kDefaultDensity;      // kg/m³

  const Spectrum& spectrum_of(int grain) const { return grain_spectra.empty() ? spectrum : grain_spectra[grain]; }
};

struct PackedGrain {
  GrainShape shape;          // spectrum + this grain's phases
  Vec2 seed{0, 0};           // Voronoi seed = polar centre, world (m)
  double theta = 0.0;        // orientation of the grain frame (rad)
  double r0 = 0.0;           // m
  double r0_fit = 0.0;       // largest r0 that fitted its cell (r0 = min(r0_fit, r_max))
  Vec2 centroid{0, 0};       // area centroid wrapped into [0,L)²
  Polygon frame_contour;     // contour in the grain frame (origin at the centroid)
  Polygon world_contour;     // R(theta)·frame_contour + centroid (not wrapped)
  double area = 0, mass = 0, inertia = 0;
  ShapeIndices indices;      // of the contour (grains.csv, the pack report)
  double cell_area = 0.0;    // m²
  int redraws = 0;           // phase redraws this grain needed
  std::vector<Circle> circles;  // ODEC circles, grain frame (filled by cluster_packing)
};

struct PackedSample {
  double L = 0.0;  // square periodic box [0,L)²
  double thickness = kDefaultThickness, density = kDefaultDensity;  // as in PackParams
  std::vector<PackedGrain> grains;
};

// Throws std::invalid_argument naming the parameter for impossible input: n < 1,
// r_min <= 0 or r_max < r_min, a box too small for n grains of r0 >= r_min, a spectrum
// whose random grains are not star-shaped (grain_spectra: one that is not n long, or
// such a spectrum, named by its grain). Deterministic for a given seed.
PackedSample generate_packing(const PackParams& p);

// ODEC circles for every grain (grain i uses ODEC seed p.seed + i). Returns the largest
// shape_loss over the grains (odec.h); throws std::runtime_error naming the grain, its
// loss, d_min and D3-independent advice when a grain's loss exceeds max_shape_loss
// (too few circles to keep the shape).
double cluster_packing(PackedSample& s, const OdecParams& p, double max_shape_loss);

}  // namespace fdem
