#include "core/binned_pair_search.h"

namespace fdem {

void sort_into_bin_rows(int n, int n_bins, const int* bin_of, const double* x3,
                        const double* radius, const int* key, BinRows& rows) {
  rows.start.assign(static_cast<std::size_t>(n_bins) + 1, 0);
  for (int i = 0; i < n; ++i) ++rows.start[bin_of[i] + 1];
  for (int b = 0; b < n_bins; ++b) rows.start[b + 1] += rows.start[b];
  rows.atom.resize(n);
  rows.x.resize(n);
  rows.y.resize(n);
  rows.z.resize(n);
  rows.radius.resize(n);
  rows.key.resize(n);
  // The next free row of each bin, filled in ascending atom order: stable.
  std::vector<int> next(rows.start.begin(), rows.start.end() - 1);
  for (int i = 0; i < n; ++i) {
    const int r = next[bin_of[i]]++;
    rows.atom[r] = i;
    rows.x[r] = x3[3 * static_cast<std::size_t>(i)];
    rows.y[r] = x3[3 * static_cast<std::size_t>(i) + 1];
    rows.z[r] = x3[3 * static_cast<std::size_t>(i) + 2];
    rows.radius[r] = radius[i];
    rows.key[r] = key[i];
  }
}

int near_atoms_above(const BinRows& rows, int i, const double xi[3], double radius_i, int key_i,
                     int bin_i, const int* stencil, int n_stencil, const PairReach& reach,
                     int* neighbours, unsigned char* touching) {
  const int* const atom = rows.atom.data();
  const double *const x = rows.x.data(), *const y = rows.y.data(), *const z = rows.z.data();
  const double* const rad = rows.radius.data();
  const int* const key = rows.key.data();
  const double xtmp = xi[0], ytmp = xi[1], ztmp = xi[2];
  const double skin = reach.skin, factor = reach.contact_distance_factor;
  int n = 0;
  // Offsets that step by one bin are neighbouring rows of the sorted atoms: walked as one
  // run, in the same order (LAMMPS's stencils step the x bin fastest). The few bins of a
  // quasi-2D sample hold one or two atoms each, so a search for the first j > i per bin
  // would cost more than testing j > i with the distance. Whole bins with no j > i (a
  // bin's last row is its largest index) are cut off the run's ends, though: LIGGGHTS
  // sorts the atoms by rows of bins, so the bins below and to the left of i's hold lower
  // indices, and their candidates, half of all, would fail the test.
  const int* const start = rows.start.data();
  for (int k = 0; k < n_stencil;) {
    int last = k;
    while (last + 1 < n_stencil && stencil[last + 1] == stencil[last] + 1) ++last;
    int first_bin = bin_i + stencil[k], last_bin = bin_i + stencil[last];
    while (first_bin <= last_bin && (start[first_bin + 1] == start[first_bin] || atom[start[first_bin + 1] - 1] <= i))
      ++first_bin;
    while (last_bin >= first_bin && (start[last_bin + 1] == start[last_bin] || atom[start[last_bin + 1] - 1] <= i))
      --last_bin;
    const int begin = start[first_bin], end = first_bin <= last_bin ? start[last_bin + 1] : begin;
    for (int r = begin; r < end; ++r) {
      // LAMMPS's expressions, in its order of operations.
      const double delx = xtmp - x[r], dely = ytmp - y[r], delz = ztmp - z[r];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radsum = (radius_i + rad[r]) * factor;
      const double cutsq = (radsum + skin) * (radsum + skin);
      neighbours[n] = atom[r];
      touching[n] = rsq < radsum * radsum;
      n += (atom[r] > i) & (rsq <= cutsq) & (key[r] != key_i);
    }
    k = last + 1;
  }
  return n;
}

}  // namespace fdem
