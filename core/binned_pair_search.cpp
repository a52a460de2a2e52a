#include "core/binned_pair_search.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define FDEM_RUN_TEST_AVX512 1
#endif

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

namespace {

// The rows a run's candidates are read from.
struct Candidates {
  const int* atom;
  const double *x, *y, *z, *radius;
  const int* key;
};

// The atom whose pairs are sought.
struct Atom {
  int i, key;
  double x, y, z, radius;
};

int test_run_one_at_a_time(const Candidates& c, int begin, int end, const Atom& a, const PairReach& reach,
                           int* neighbours, unsigned char* touching, int n) {
  const double skin = reach.skin, factor = reach.contact_distance_factor;
  for (int r = begin; r < end; ++r) {
    // LAMMPS's expressions, in its order of operations.
    const double delx = a.x - c.x[r], dely = a.y - c.y[r], delz = a.z - c.z[r];
    const double rsq = delx * delx + dely * dely + delz * delz;
    const double radsum = (a.radius + c.radius[r]) * factor;
    const double cutsq = (radsum + skin) * (radsum + skin);
    neighbours[n] = c.atom[r];
    touching[n] = rsq < radsum * radsum;
    n += (c.atom[r] > a.i) & (rsq <= cutsq) & (c.key[r] != a.key);
  }
  return n;
}

#ifdef FDEM_RUN_TEST_AVX512
// The same expressions on eight candidates per instruction; the kept atoms and their
// overlap flags are packed in order (compressed). The file is compiled with
// -ffp-contract=off, so that no multiply and add is fused into one rounding here (the
// one-at-a-time test, for x86-64 without FMA, has none).
__attribute__((target("avx512f,avx512vl"))) int test_run_avx512(
    const Candidates& c, int begin, int end, const Atom& a, const PairReach& reach, int* neighbours,
    unsigned char* touching, int n) {
  const __m512d xi = _mm512_set1_pd(a.x), yi = _mm512_set1_pd(a.y), zi = _mm512_set1_pd(a.z);
  const __m512d radius_i = _mm512_set1_pd(a.radius), factor = _mm512_set1_pd(reach.contact_distance_factor);
  const __m512d skin = _mm512_set1_pd(reach.skin);
  const __m256i index_i = _mm256_set1_epi32(a.i), key_i = _mm256_set1_epi32(a.key);
  for (int r = begin; r < end; r += 8) {
    // The last eight or fewer: masked loads read nothing beyond the run.
    const __mmask8 in_run = end - r >= 8 ? 0xFF : static_cast<__mmask8>((1u << (end - r)) - 1);
    const __m512d delx = _mm512_sub_pd(xi, _mm512_maskz_loadu_pd(in_run, c.x + r));
    const __m512d dely = _mm512_sub_pd(yi, _mm512_maskz_loadu_pd(in_run, c.y + r));
    const __m512d delz = _mm512_sub_pd(zi, _mm512_maskz_loadu_pd(in_run, c.z + r));
    const __m512d rsq = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(delx, delx), _mm512_mul_pd(dely, dely)),
                                      _mm512_mul_pd(delz, delz));
    const __m512d radsum =
        _mm512_mul_pd(_mm512_add_pd(radius_i, _mm512_maskz_loadu_pd(in_run, c.radius + r)), factor);
    const __m512d reach_r = _mm512_add_pd(radsum, skin);
    const __mmask8 overlaps = _mm512_cmp_pd_mask(rsq, _mm512_mul_pd(radsum, radsum), _CMP_LT_OQ);
    const __mmask8 in_reach = _mm512_cmp_pd_mask(rsq, _mm512_mul_pd(reach_r, reach_r), _CMP_LE_OQ);
    const __m256i atom = _mm256_maskz_loadu_epi32(in_run, c.atom + r);
    const __m256i key = _mm256_maskz_loadu_epi32(in_run, c.key + r);
    const __mmask8 keep = in_run & in_reach & _mm256_cmpgt_epi32_mask(atom, index_i) &
                          _mm256_cmpneq_epi32_mask(key, key_i);
    // Packed in a register and stored whole (the slack takes the lanes beyond the kept
    // ones): a compressing store to memory is much slower on AMD's processors.
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(neighbours + n), _mm256_maskz_compress_epi32(keep, atom));
    const __m256i flags = _mm256_maskz_compress_epi32(keep, _mm256_maskz_set1_epi32(overlaps, 1));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(touching + n), _mm256_maskz_cvtepi32_epi8(0xFF, flags));
    n += __builtin_popcount(keep);
  }
  return n;
}
#endif

}  // namespace

bool run_test_is_vectorised() {
#ifdef FDEM_RUN_TEST_AVX512
  static const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return avx512;
#else
  return false;
#endif
}

int near_atoms_above(const BinRows& rows, int i, const double xi[3], double radius_i, int key_i,
                     int bin_i, const int* stencil, int n_stencil, const PairReach& reach,
                     int* neighbours, unsigned char* touching, RunTest test) {
  const Candidates c{rows.atom.data(), rows.x.data(), rows.y.data(), rows.z.data(), rows.radius.data(),
                     rows.key.data()};
  const Atom a{i, key_i, xi[0], xi[1], xi[2], radius_i};
#ifdef FDEM_RUN_TEST_AVX512
  const bool eight = test == RunTest::fastest && run_test_is_vectorised();
#endif
  int n = 0;
  // Offsets that step by one bin are neighbouring rows of the sorted atoms: walked as one
  // run, in the same order (LAMMPS's stencils step the x bin fastest). The few bins of a
  // quasi-2D sample hold one or two atoms each, so a search for the first j > i per bin
  // would cost more than testing j > i with the distance. Whole bins with no j > i (a
  // bin's last row is its largest index) are cut off the run's ends, though: LIGGGHTS
  // sorts the atoms by rows of bins, so the bins below and to the left of i's hold lower
  // indices, and their candidates, half of all, would fail the test.
  const int* const start = rows.start.data();
  const int* const atom = c.atom;
  for (int k = 0; k < n_stencil;) {
    int last = k;
    while (last + 1 < n_stencil && stencil[last + 1] == stencil[last] + 1) ++last;
    int first_bin = bin_i + stencil[k], last_bin = bin_i + stencil[last];
    while (first_bin <= last_bin && (start[first_bin + 1] == start[first_bin] || atom[start[first_bin + 1] - 1] <= i))
      ++first_bin;
    while (last_bin >= first_bin && (start[last_bin + 1] == start[last_bin] || atom[start[last_bin + 1] - 1] <= i))
      --last_bin;
    const int begin = start[first_bin], end = first_bin <= last_bin ? start[last_bin + 1] : begin;
#ifdef FDEM_RUN_TEST_AVX512
    if (eight) n = test_run_avx512(c, begin, end, a, reach, neighbours, touching, n);
    else
#endif
      n = test_run_one_at_a_time(c, begin, end, a, reach, neighbours, touching, n);
    k = last + 1;
  }
  return n;
}

}  // namespace fdem
