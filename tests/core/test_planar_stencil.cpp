#include "core/planar_stencil.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

// A stencil in LAMMPS's order (k outer, then j, then i) over |i| ≤ sx, |j| ≤ sy, |k| ≤ sz,
// with the (i, j, k) of each offset.
struct Stencil {
  std::vector<int> offsets;
  std::vector<int> ks;
};

Stencil full_stencil(int sx, int sy, int sz, int mbinx, int mbiny) {
  Stencil s;
  for (int k = -sz; k <= sz; ++k)
    for (int j = -sy; j <= sy; ++j)
      for (int i = -sx; i <= sx; ++i) {
        s.offsets.push_back(k * mbiny * mbinx + j * mbinx + i);
        s.ks.push_back(k);
      }
  return s;
}

TEST(PlanarStencil, KeepsTheInPlaneOffsetsInTheirOrder) {
  // The smallest grid LAMMPS pads around a stencil of two bins each way: 2 sx + 3 bins.
  for (const int m : {7, 8, 90}) {
    const Stencil s = full_stencil(2, 2, 2, m, m + 1);
    std::vector<int> expected;
    for (std::size_t q = 0; q < s.offsets.size(); ++q)
      if (s.ks[q] == 0) expected.push_back(s.offsets[q]);
    std::vector<int> offsets = s.offsets;
    const int kept = fdem::keep_in_plane_offsets(offsets.data(), static_cast<int>(offsets.size()), m, m + 1);
    ASSERT_EQ(kept, 25) << "grid " << m;
    offsets.resize(kept);
    EXPECT_EQ(offsets, expected) << "grid " << m;
  }
}

TEST(PlanarStencil, AStencilWithoutZStepsIsLeftAsItIs) {
  const Stencil s = full_stencil(3, 1, 0, 10, 6);
  std::vector<int> offsets = s.offsets;
  EXPECT_EQ(fdem::keep_in_plane_offsets(offsets.data(), static_cast<int>(offsets.size()), 10, 6),
            static_cast<int>(s.offsets.size()));
  EXPECT_EQ(offsets, s.offsets);
}

TEST(PlanarStencil, AHalfStencilKeepsItsOwnLayer) {
  // Newton's half stencils hold k ≥ 0 only (and j ≥ 0 in the k = 0 layer): the k = 0
  // part is kept, every layer above is dropped.
  std::vector<int> offsets, expected;
  const int mbinx = 9, mbiny = 11;
  for (int k = 0; k <= 2; ++k)
    for (int j = (k == 0 ? 0 : -2); j <= 2; ++j)
      for (int i = -2; i <= 2; ++i) {
        offsets.push_back(k * mbiny * mbinx + j * mbinx + i);
        if (k == 0) expected.push_back(offsets.back());
      }
  const int kept = fdem::keep_in_plane_offsets(offsets.data(), static_cast<int>(offsets.size()), mbinx, mbiny);
  offsets.resize(kept);
  EXPECT_EQ(offsets, expected);
}

}  // namespace
