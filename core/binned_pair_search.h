#pragma once
// The near pairs of binned atoms, found in the order of LAMMPS's granular half-list build
// (Neighbor::granular_bin_no_newton, newton off), for the project's own build of that
// list (liggghts_plugin/fdem_neighbor.h), which must give LAMMPS's lists to the bit.
//
// The order: for atom i, the bins ibin + stencil[k] in stencil order; in each bin the
// atoms j > i in ascending index (LAMMPS links a bin's atoms in that order); a pair kept
// when j is not excluded from i and lies within the reach of i,
//   rsq <= (radsum + skin)², radsum = (r_i + r_j) × contact-distance factor,
// with LAMMPS's operations in its order, so that the same pairs pass the same test.
//
// Why rows: LAMMPS walks a bin as a linked list through the atoms, one dependent load per
// candidate, and tests every j <= i before skipping it. Here each bin is a contiguous row
// of copies of its atoms' coordinates, radii and exclusion keys, and the bins of a stencil
// row are one run of rows: the candidates stream from memory, and the test of a candidate
// (j > i included) has no branch, eight candidates at a time where the processor has
// AVX-512.
#include <vector>

namespace fdem {

// Atoms sorted into bins: bin b holds rows start[b] .. start[b + 1), its atoms in
// ascending index, with copies of their x, y, z, radius and exclusion key.
struct BinRows {
  std::vector<int> start;
  std::vector<int> atom;
  std::vector<double> x, y, z, radius;
  std::vector<int> key;
};

// Sorts atoms 0 .. n−1 into bins 0 .. n_bins − 1 (bin_of[i]) by a stable counting sort.
// `x3`: x, y, z of atom i at x3[3i .. 3i + 2]. `key`: two atoms are excluded from each
// other's lists when their keys are equal (an atom's key must differ from every other
// atom's unless the pair is excluded).
void sort_into_bin_rows(int n, int n_bins, const int* bin_of, const double* x3,
                        const double* radius, const int* key, BinRows& rows);

struct PairReach {
  double skin = 0.0;
  double contact_distance_factor = 1.0;
};

// How the candidates of a run of rows are tested: eight at a time with the processor's
// AVX-512 instructions where it has them (the same operations on each candidate, in the
// same order, so the same pairs and flags), or one at a time.
enum class RunTest { fastest, one_at_a_time };

// Whether RunTest::fastest tests eight candidates at a time on this processor.
bool run_test_is_vectorised();

// Room the output arrays of near_atoms_above need beyond the rows of the stencil's bins:
// a vector test stores eight candidates' atoms and flags at once.
constexpr int kRunTestSlack = 8;

// The atoms j > i of the bins bin_i + stencil[0 .. n_stencil), in the build's order, that
// pass the reach test and are not excluded from i: written to neighbours[0 .. n), n
// returned, and touching[m] = 1 where the pair overlaps (rsq < radsum², where LAMMPS
// carries a pair's contact history over). Both arrays need room for every row of the
// stencil's bins plus kRunTestSlack.
int near_atoms_above(const BinRows& rows, int i, const double xi[3], double radius_i, int key_i,
                     int bin_i, const int* stencil, int n_stencil, const PairReach& reach,
                     int* neighbours, unsigned char* touching, RunTest test = RunTest::fastest);

}  // namespace fdem
