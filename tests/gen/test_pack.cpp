// fourier_gen pack: count, radius range, no overlaps (exact), periodic wrap, determinism,
// discs (D3 = 0) and irregular grains (D3 = 0.18), bad input.
#include "core/grain_template_library.h"
#include "core/packing_reader.h"
#include "core/overlap_check.h"
#include "fourier_gen/packing_writer.h"
#include "packing_fixture.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fdem {
namespace {

using test::small_pack;
using test::TempDir;

std::vector<Polygon> contours_of(const PackedSample& s) {
  std::vector<Polygon> c;
  for (const auto& g : s.grains) c.push_back(g.world_contour);
  return c;
}

class PackD3 : public ::testing::TestWithParam<double> {};

TEST_P(PackD3, CountRadiusRangeNoOverlapAndWrap) {
  const PackParams p = small_pack(200, GetParam(), 7);
  const PackedSample s = generate_packing(p);
  ASSERT_EQ(s.grains.size(), 200u);
  double area = 0;
  bool crosses_edge = false;
  for (const PackedGrain& g : s.grains) {
    EXPECT_GE(g.r0, p.r_min * (1 - 1e-12));
    EXPECT_LE(g.r0, p.r_max);
    EXPECT_GE(g.centroid.x(), 0.0);
    EXPECT_LT(g.centroid.x(), s.L);
    EXPECT_GE(g.centroid.y(), 0.0);
    EXPECT_LT(g.centroid.y(), s.L);
    EXPECT_NEAR(polygon_properties(g.world_contour).area, g.area, 1e-12 * g.area);
    EXPECT_LT((polygon_properties(g.world_contour).centroid - g.centroid).norm(), 1e-9 * g.r0);
    EXPECT_LE(g.area, g.cell_area);
    area += g.area;
    for (const Vec2& v : g.world_contour) crosses_edge |= v.x() < 0 || v.x() >= s.L || v.y() < 0 || v.y() >= s.L;
  }
  // Contours are not wrapped, so some must stick out of the box: the check must see
  // them through the periodic images.
  EXPECT_TRUE(crosses_edge);
  EXPECT_TRUE(find_overlaps(contours_of(s), s.L, s.L).empty());
  // Packing2D's default target was 0.65 (reached 0.53); ours must beat its reached value.
  EXPECT_GT(area / (s.L * s.L), 0.6);
}

INSTANTIATE_TEST_SUITE_P(DiscsAndIrregular, PackD3, ::testing::Values(0.0, 0.18));

TEST(Pack, SameSeedSameSampleOtherSeedOther) {
  const PackedSample a = generate_packing(small_pack(100, 0.12, 11));
  const PackedSample b = generate_packing(small_pack(100, 0.12, 11));
  const PackedSample c = generate_packing(small_pack(100, 0.12, 12));
  ASSERT_EQ(a.grains.size(), b.grains.size());
  EXPECT_EQ(a.L, b.L);
  bool differs = a.L != c.L;
  for (std::size_t i = 0; i < a.grains.size(); ++i) {
    EXPECT_EQ(a.grains[i].world_contour, b.grains[i].world_contour);
    EXPECT_EQ(a.grains[i].theta, b.grains[i].theta);
    differs |= a.grains[i].centroid != c.grains[i].centroid;
  }
  EXPECT_TRUE(differs);
}

TEST(Pack, FolderIsByteIdenticalForSameSeedAndReadsBack) {
  TempDir tmp("pack_det");
  for (const char* name : {"a", "b"}) {
    PackedSample s = generate_packing(small_pack(60, 0.12, 5));
    cluster_packing(s, OdecParams{}, 1.0);
    write_packing_folder(s, {{"seed", 5}}, tmp / name, false);
  }
  for (const char* f : {"packing.json", "grains.csv", "contours.csv", "circles.csv", "template_library.txt",
                        "sample.vtp", "circles.vtp", "preview.png"}) {
    const std::string a = test::slurp(tmp / (std::string("a/") + f)), b = test::slurp(tmp / (std::string("b/") + f));
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f << " differs between two runs with the same seed";
  }
  const Packing p = read_packing(tmp / "a");
  ASSERT_EQ(p.grains.size(), 60u);
  EXPECT_EQ(p.meta["seed"], 5);
  EXPECT_EQ(p.Lx, p.Ly);
  EXPECT_EQ(read_template_library(tmp / "a/template_library.txt").size(), 60u);
  for (std::size_t i = 0; i < p.grains.size(); ++i) {
    const PackingGrain& g = p.grains[i];
    EXPECT_EQ(g.id, static_cast<int>(i));
    EXPECT_NEAR(polygon_properties(p.contours[i]).area, g.area, 1e-9 * g.area);
    EXPECT_NEAR(g.mass, g.area * p.thickness * p.density, 1e-9 * g.mass);
    // Circles sit inside the grain (centres within its contour's reach).
    for (const PackingCircle& c : p.circles[i]) EXPECT_LT(circle_in_grain_frame(g, c).norm(), 2 * g.r0);
  }
}

TEST(Pack, BadInputIsRejectedWithClearMessages) {
  PackParams p = small_pack(200, 0.12, 1);
  p.box = 0.05;  // 200 grains of r0 >= 6 mm need ~0.19 m
  try {
    generate_packing(p);
    FAIL() << "box too small accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("too large for the domain"), std::string::npos) << e.what();
  }
  p = small_pack(50, 0.12, 1);
  p.r_min = 7e-3;
  p.r_max = 6e-3;
  EXPECT_THROW(generate_packing(p), std::invalid_argument);
  p = small_pack(50, 0.12, 1);
  p.spectrum.D[3] = 0.9;  // not star-shaped for most phases
  p.spectrum.D[4] = 0.5;
  EXPECT_THROW(generate_packing(p), std::invalid_argument);
}

TEST(PackCli, BadInputLeavesNoFolder) {
  TempDir tmp("pack_cli");
  std::string out;
  EXPECT_NE(test::run_fourier_gen("pack --n 200 --d3 0.12 --box 0.05 --out " + tmp / "p", out, tmp), 0);
  EXPECT_NE(out.find("too large for the domain"), std::string::npos) << out;
  std::ofstream(tmp / "bad_spectrum.txt") << "3 0.1\n4 abc\n";
  EXPECT_NE(test::run_fourier_gen("pack --n 50 --spectrum " + tmp / "bad_spectrum.txt" + " --out " + tmp / "p", out, tmp), 0);
  EXPECT_NE(out.find("bad_spectrum.txt"), std::string::npos) << out;
  EXPECT_NE(test::run_fourier_gen("pack --n 50 --d3 0.12 --radius-min 0.007 --radius-max 0.006 --out " + tmp / "p", out, tmp), 0);
  EXPECT_NE(out.find("radius range"), std::string::npos) << out;
  for (const auto& e : std::filesystem::directory_iterator(tmp.path))
    EXPECT_TRUE(e.path().filename() == "cli.log" || e.path().filename() == "bad_spectrum.txt") << e.path();
}

}  // namespace
}  // namespace fdem
