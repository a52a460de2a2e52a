#pragma once
// Small packing folders for the plugin tests, written by the test code itself: a square
// lattice of two-circle clumps ("dimers") with random orientations, in the format of
// `fourier_gen pack` (docs/formats.md), so the tests do not depend on the generator.
// The dimer and disc folders have no contours.csv and no template_library.txt (both
// optional, docs/formats.md), so fdem/insert does not test them for overlaps; the
// polygon folders have every data file, as `fourier_gen pack` writes them.
#include "core/circle.h"
#include "core/polygon.h"

#include <string>
#include <vector>

namespace fdem::test {

struct DimerLattice {
  int nx = 10, ny = 10;         // grains per row / column
  double radius = 3.25e-3;      // circle radius (m)
  double half_gap = 2.0e-3;     // circle centre offset from the grain centroid (m)
  double spacing = 10.6e-3;     // lattice spacing (m): > 2(half_gap + radius), no overlaps
  double thickness = 1.0;
  double density = 2650.0;
  unsigned seed = 1;
};

// Writes DIR/packing.json, grains.csv, circles.csv. Returns the number of grains.
int write_dimer_packing(const std::string& dir, const DimerLattice& lattice);

// One dimer of the lattice's shape (radius, half_gap, thickness, density) at a chosen
// centroid and orientation, in an Lx × Ly cell: for runs that need a grain at a given
// place, e.g. at a corner of the periodic cell.
struct PlacedDimer {
  double x = 0.0, y = 0.0, theta = 0.0;
};
void write_dimer_packing(const std::string& dir, const DimerLattice& shape, double lx,
                         double ly, const std::vector<PlacedDimer>& grains);

// Discs (one circle per grain, mass π r² t ρ, polar inertia m r²/2) at given centres, in
// an Lx × Ly cell: for runs whose answer is known analytically (two-grain contacts,
// collisions, lattices).
struct PlacedDisc {
  double x = 0.0, y = 0.0, r = 0.0;
};
void write_disc_packing(const std::string& dir, double lx, double ly,
                        const std::vector<PlacedDisc>& discs, double thickness = 1.0,
                        double density = 2650.0);

// Clumps of separate circles at a chosen centre and orientation, in an Lx × Ly cell: for
// runs whose geometry needs the circles of one body apart (two bodies crossed about one
// centre, a hub inside a dumbbell). The circles are given in the grain frame, about their
// area centroid (the body's centre of mass); no two of one clump may overlap, so the
// grain's area is Σ π r², its mass area·t·ρ and its polar inertia Σ m_k (r_k²/2 + |d_k|²)
// exactly. No contours (the grains are not tested for overlaps: they may touch on
// purpose); r0 is the radius of the disc of the same area. Throws std::invalid_argument
// if circles of a clump overlap or their area centroid is not the origin.
struct PlacedClump {
  std::vector<Circle> circles;
  double x = 0.0, y = 0.0, theta = 0.0;
};
void write_clump_packing(const std::string& dir, double lx, double ly,
                         const std::vector<PlacedClump>& clumps, double thickness = 1.0,
                         double density = 2650.0);

// Polygonal grains with their circles, every data file of a packing folder (packing.json
// listing them, grains.csv, contours.csv, circles.csv, template_library.txt): for runs
// that need the contours, e.g. to be refused for overlapping grains. The outline and
// the circles are in the grain frame (origin at the outline's area centroid, outline
// counter-clockwise); r0 is the outline's mean vertex distance from its centroid.
struct PlacedPolygon {
  Polygon outline;
  std::vector<Circle> circles;
  double x = 0.0, y = 0.0, theta = 0.0;
};
void write_polygon_packing(const std::string& dir, double lx, double ly,
                           const std::vector<PlacedPolygon>& grains, double thickness = 1.0,
                           double density = 2650.0);

// A square of side 2·half centred on its centroid, counter-clockwise.
Polygon square_outline(double half);

}  // namespace fdem::test
