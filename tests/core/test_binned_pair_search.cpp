#include "core/binned_pair_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

namespace {

// Atoms on a grid of bins mx × my × mz (bin edge 1), with radii, exclusion keys and the
// stencil of LAMMPS's order (z outer, then y, then x) over |i|, |j| <= s and |k| <= sz.
struct Scene {
  int mx, my, mz;
  std::vector<double> x3, radius;
  std::vector<int> bin_of, key;
  std::vector<int> stencil;
  int n() const { return static_cast<int>(radius.size()); }
};

Scene make_scene(unsigned seed, int n, int s, int sz, bool planar) {
  Scene sc;
  sc.mx = 2 * s + 9;
  sc.my = 2 * s + 7;
  sc.mz = planar ? 1 : 2 * sz + 3;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(s, sc.mx - s), uy(s, sc.my - s), uz(sz, sc.mz - sz), ur(0.1, 0.5);
  std::uniform_int_distribution<int> body(0, n / 4);
  for (int i = 0; i < n; ++i) {
    const double p[3] = {ux(rng), uy(rng), planar ? 0.0 : uz(rng)};
    sc.x3.insert(sc.x3.end(), p, p + 3);
    sc.radius.push_back(ur(rng));
    const int b = static_cast<int>(p[2]) * sc.my * sc.mx + static_cast<int>(p[1]) * sc.mx + static_cast<int>(p[0]);
    sc.bin_of.push_back(b);
    // Every third atom in a body shared with others, the rest alone (a key of its own).
    sc.key.push_back(i % 3 == 0 ? body(rng) : -1 - i);
  }
  for (int k = planar ? 0 : -sz; k <= (planar ? 0 : sz); ++k)
    for (int j = -s; j <= s; ++j)
      for (int i = -s; i <= s; ++i) sc.stencil.push_back(k * sc.my * sc.mx + j * sc.mx + i);
  return sc;
}

// Neighbor::granular_bin_no_newton's walk: bins as linked lists through the atoms, filled
// in reverse so that each lists its atoms in ascending order, and the tests in its order.
std::vector<std::pair<int, bool>> linked_walk(const Scene& sc, int i, const fdem::PairReach& reach) {
  const int nbins = sc.mx * sc.my * sc.mz;
  std::vector<int> head(nbins, -1), next(sc.n(), -1);
  for (int a = sc.n() - 1; a >= 0; --a) {
    next[a] = head[sc.bin_of[a]];
    head[sc.bin_of[a]] = a;
  }
  std::vector<std::pair<int, bool>> found;
  const double* xi = &sc.x3[3 * i];
  for (const int offset : sc.stencil)
    for (int j = head[sc.bin_of[i] + offset]; j >= 0; j = next[j]) {
      if (j <= i) continue;
      if (sc.key[i] == sc.key[j]) continue;
      const double delx = xi[0] - sc.x3[3 * j], dely = xi[1] - sc.x3[3 * j + 1], delz = xi[2] - sc.x3[3 * j + 2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radsum = (sc.radius[i] + sc.radius[j]) * reach.contact_distance_factor;
      const double cutsq = (radsum + reach.skin) * (radsum + reach.skin);
      if (rsq <= cutsq) found.emplace_back(j, rsq < radsum * radsum);
    }
  return found;
}

// near_atoms_above for every atom of the scene: its pairs and overlap flags. The output
// arrays are exactly as large as the function asks, so that a write beyond them is a
// heap overflow for the sanitizer build.
std::vector<std::vector<std::pair<int, bool>>> row_walks(const Scene& sc, const fdem::PairReach& reach,
                                                         fdem::RunTest test) {
  fdem::BinRows rows;
  fdem::sort_into_bin_rows(sc.n(), sc.mx * sc.my * sc.mz, sc.bin_of.data(), sc.x3.data(), sc.radius.data(),
                           sc.key.data(), rows);
  std::vector<int> neighbours(sc.n() + fdem::kRunTestSlack);
  std::vector<unsigned char> touching(sc.n() + fdem::kRunTestSlack);
  std::vector<std::vector<std::pair<int, bool>>> walks(sc.n());
  for (int i = 0; i < sc.n(); ++i) {
    const int n = fdem::near_atoms_above(rows, i, &sc.x3[3 * i], sc.radius[i], sc.key[i], sc.bin_of[i],
                                         sc.stencil.data(), static_cast<int>(sc.stencil.size()), reach,
                                         neighbours.data(), touching.data(), test);
    for (int m = 0; m < n; ++m) walks[i].emplace_back(neighbours[m], touching[m] != 0);
  }
  return walks;
}

// Every atom's walk over the rows, with the candidates tested one at a time and with the
// fastest test of this processor (eight at a time with AVX-512), against its linked walk;
// returns how many pairs were found and how many of them overlap.
std::pair<long, long> expect_linked_walks(const Scene& sc, const fdem::PairReach& reach, const char* what) {
  const auto one = row_walks(sc, reach, fdem::RunTest::one_at_a_time);
  const auto fastest = row_walks(sc, reach, fdem::RunTest::fastest);
  const char* fastest_name = fdem::run_test_is_vectorised() ? "eight at a time" : "one at a time";
  long pairs = 0, touches = 0;
  for (int i = 0; i < sc.n(); ++i) {
    const auto expected = linked_walk(sc, i, reach);
    EXPECT_EQ(one[i], expected) << what << ", one at a time: atom " << i;
    EXPECT_EQ(fastest[i], expected) << what << ", " << fastest_name << ": atom " << i;
    pairs += static_cast<long>(expected.size());
    for (const auto& p : expected) touches += p.second;
  }
  return {pairs, touches};
}

TEST(BinnedPairSearch, RowsKeepEachBinsAtomsInAscendingOrder) {
  const Scene sc = make_scene(3, 500, 2, 0, true);
  fdem::BinRows rows;
  fdem::sort_into_bin_rows(sc.n(), sc.mx * sc.my, sc.bin_of.data(), sc.x3.data(), sc.radius.data(),
                           sc.key.data(), rows);
  ASSERT_EQ(rows.start.back(), sc.n());
  for (int b = 0; b < sc.mx * sc.my; ++b)
    for (int r = rows.start[b]; r < rows.start[b + 1]; ++r) {
      const int a = rows.atom[r];
      EXPECT_EQ(sc.bin_of[a], b);
      if (r > rows.start[b]) EXPECT_LT(rows.atom[r - 1], a);
      EXPECT_EQ(rows.x[r], sc.x3[3 * a]);
      EXPECT_EQ(rows.y[r], sc.x3[3 * a + 1]);
      EXPECT_EQ(rows.radius[r], sc.radius[a]);
      EXPECT_EQ(rows.key[r], sc.key[a]);
    }
}

// The pairs, their order and their overlap flags are those of LAMMPS's linked walk, for a
// one-layer sample (the project's case: runs of five bins) and a 3D one (runs broken
// between the z layers), with a contact-distance factor other than 1.
TEST(BinnedPairSearch, FindsTheLinkedBinWalksPairsInItsOrder) {
  for (const unsigned seed : {1u, 2u, 3u}) {
    const Scene planar = make_scene(seed, 900, 2, 0, true), solid = make_scene(seed, 1500, 2, 1, false);
    const struct {
      const Scene& scene;
      fdem::PairReach reach;
      const char* what;
    } cases[] = {{planar, {0.3, 1.0}, "planar"}, {solid, {0.25, 1.0}, "3D"}, {planar, {0.2, 1.1}, "factor 1.1"}};
    for (const auto& c : cases) {
      const auto [pairs, touches] = expect_linked_walks(c.scene, c.reach, c.what);
      // The scene must exercise what is compared: pairs in reach, overlaps, exclusions.
      EXPECT_GT(pairs, 5 * c.scene.n()) << c.what;
      EXPECT_GT(touches, c.scene.n() / 2) << c.what;
    }
  }
}

// A stencil whose offsets do not step by one bin anywhere (every other x bin) is walked
// bin by bin, in its order.
TEST(BinnedPairSearch, WalksAStencilWithGapsInItsOrder) {
  Scene sc = make_scene(7, 900, 2, 0, true);
  std::vector<int> sparse;
  for (std::size_t k = 0; k < sc.stencil.size(); k += 2) sparse.push_back(sc.stencil[k]);
  sc.stencil = sparse;
  const auto [pairs, touches] = expect_linked_walks(sc, {0.3, 1.0}, "gaps");
  EXPECT_GT(pairs, sc.n());
  EXPECT_GT(touches, 0);
}

// The atoms renumbered in the order of their bins, as LIGGGHTS's spatial sort leaves
// them, with a share of them swapped at random, as the atoms that have changed bins since
// the last sort are: most bins of the stencil below and to the left of an atom's then hold
// only lower indices and are cut off the walk, the others not.
Scene sorted_by_bins(const Scene& unsorted, double share_swapped, unsigned seed) {
  std::vector<int> order(unsorted.n());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return unsorted.bin_of[a] < unsorted.bin_of[b]; });
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> any(0, unsorted.n() - 1);
  for (int k = 0; k < share_swapped * unsorted.n(); ++k) {
    const int a = any(rng), b = any(rng);  // in this order: the scene must not depend on the compiler's
    std::swap(order[a], order[b]);
  }
  Scene sc = unsorted;
  for (int i = 0; i < sc.n(); ++i) {
    const int a = order[i];
    std::copy_n(&unsorted.x3[3 * a], 3, &sc.x3[3 * i]);
    sc.radius[i] = unsorted.radius[a];
    sc.bin_of[i] = unsorted.bin_of[a];
    sc.key[i] = unsorted.key[a] < 0 ? -1 - i : unsorted.key[a];
  }
  return sc;
}

TEST(BinnedPairSearch, AtomsSortedByBinsGiveTheLinkedWalksPairs) {
  for (const double swapped : {0.0, 0.1, 0.5})
    for (const unsigned seed : {4u, 5u}) {
      const Scene sc = sorted_by_bins(make_scene(seed, 900, 2, 0, true), swapped, seed);
      const auto [pairs, touches] = expect_linked_walks(sc, {0.3, 1.0}, "sorted");
      EXPECT_GT(pairs, 5 * sc.n());
      EXPECT_GT(touches, sc.n() / 2);
    }
}

}  // namespace
