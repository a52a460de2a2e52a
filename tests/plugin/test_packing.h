#pragma once
// Small packing folders for the plugin tests, written by the test code itself: a square
// lattice of two-circle clumps ("dimers") with random orientations, in the format of
// `fourier_gen pack` (docs/formats.md), so the tests do not depend on the generator.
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

}  // namespace fdem::test
