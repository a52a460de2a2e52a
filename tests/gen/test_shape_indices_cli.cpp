// Issue 30, items 3 and 4: the shape indices in grains.csv of pack (the old columns first,
// in their order), in the pack and check reports, and in analyze; analyze --image drops
// the grains that touch the image border, flags the merged blobs, and says so.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/csv_table.h"
#include "core/packing_reader.h"
#include "core/shape_indices.h"
#include "fourier_gen/grain_files.h"
#include "packing_fixture.h"

using namespace fdem;
using fdem::test::slurp;
using fdem::test::TempDir;
using fdem::test::write_text;

namespace {

int run(const std::string& args, std::string& out, const TempDir& t) { return fdem::test::run_fourier_gen(args, out, t, 120); }

struct Disc {
  double x, y, r;
};

// A W x H ASCII PGM of bright discs on black (pixel centres at integer x, y; y up).
std::string discs_pgm(const std::vector<Disc>& discs, int W, int H) {
  std::string img = fmt::format("P2\n{} {}\n1\n", W, H);
  for (int row = 0; row < H; ++row) {
    for (int x = 0; x < W; ++x) {
      const int y = H - 1 - row;
      bool in = false;
      for (const Disc& d : discs) in = in || std::hypot(x - d.x, y - d.y) <= d.r;
      img += in ? "1 " : "0 ";
    }
    img += "\n";
  }
  return img;
}

bool has(const std::string& out, const std::string& what) { return out.find(what) != std::string::npos; }

}  // namespace

TEST(ShapeIndicesCli, PackWritesThemAfterTheOldColumnsAndBothReportsSummariseThem) {
  TempDir t("shape_pack");
  std::string out;
  ASSERT_EQ(run("pack --n 20 --d3 0.12 --seed 3 --out " + (t / "pk"), out, t), 0) << out;
  EXPECT_TRUE(has(out, "shape indices of 20 grains (mean ± sd; 10 %, 50 %, 90 % quantiles):")) << out;
  const CsvTable grains = read_csv_table(t / "pk/grains.csv");
  std::vector<std::string> header{"id", "x", "y", "theta", "r0", "area", "mass", "inertia"};
  header.insert(header.end(), shape_index_names().begin(), shape_index_names().end());
  EXPECT_EQ(grains.header, header);
  // The columns are the indices of the grain's own contour, here its rotated copy of
  // contours.csv: equal to round-off but for those of the inscribed circle, which the
  // search finds to 1e-4 of the bounding box, itself turned (4e-4 of R_in); roundness
  // moves more (2e-3), a corner's ends being where the curvature crosses 1/R_in.
  const Packing p = read_packing(t / "pk", {/*contours=*/true});
  ASSERT_EQ(grains.rows.size(), 20u);
  for (std::size_t i = 0; i < grains.rows.size(); ++i) {
    const std::vector<double> want = shape_index_values(shape_indices(p.contours[i]));
    for (std::size_t k = 0; k < want.size(); ++k) {
      const std::string& name = shape_index_names()[k];
      EXPECT_NEAR(grains.at(i, name), want[k], name == "roundness" ? 2e-3 : name == "sphericity" ? 4e-4 : 1e-9) << i << " " << name;
    }
  }
  const nlohmann::json meta = nlohmann::json::parse(slurp(t / "pk/packing.json"));
  for (const std::string& name : shape_index_names())
    for (const char* key : {"mean", "std", "q10", "q50", "q90"})
      EXPECT_TRUE(meta["stats"]["shape_indices"][name].contains(key)) << name << " " << key;

  ASSERT_EQ(run("check " + (t / "pk") + " --json " + (t / "c.json"), out, t), 0) << out;
  EXPECT_TRUE(has(out, "shape indices of 20 grains")) << out;
  const nlohmann::json check = nlohmann::json::parse(slurp(t / "c.json"));
  EXPECT_NEAR(check["shape_indices"]["solidity"]["mean"].get<double>(),
              meta["stats"]["shape_indices"]["solidity"]["mean"].get<double>(), 1e-9);
}

TEST(ShapeIndicesCli, AnalyzeOfAContourPrintsThem) {
  TempDir t("shape_contour");
  std::string out;
  const double s = 0.002;
  Polygon square;  // the edges cut in 50 so that the descriptor has points to sample
  const Vec2 corners[4] = {{-s, -s}, {s, -s}, {s, s}, {-s, s}};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 50; ++k) square.push_back(corners[c] + (corners[(c + 1) % 4] - corners[c]) * (k / 50.0));
  write_contour_csv(t / "sq.csv", square);
  ASSERT_EQ(run("analyze --in " + (t / "sq.csv"), out, t), 0) << out;
  for (const char* line : {"aspect_ratio 1.0000", "feret_ratio 1.4142", "circularity 0.7854", "solidity 1.0000",
                           "sphericity 0.7071"})
    EXPECT_TRUE(has(out, line)) << line << "\n" << out;
}

// Three whole discs, a fourth cut by the right border, two overlapping by a pixel, which
// the threshold traces as one outline, and a speck of 6 pixels on the bottom border, too
// small (--min-pixels 50) to count as a grain.
TEST(ShapeIndicesCli, AnalyzeImageDropsBorderGrainsAndFlagsTouchingOnes) {
  TempDir t("shape_image");
  std::string out;
  const double r = 12;
  write_text(t / "sand.pgm",
             discs_pgm({{25, 70, r}, {65, 70, r}, {25, 28, r}, {150, 75, r}, {90, 30, r}, {113, 30, r}, {80, 0, 1.5}},
                       160, 100));
  ASSERT_EQ(run("analyze --image " + (t / "sand.pgm") + " --grains " + (t / "g.csv"), out, t), 0) << out;
  EXPECT_TRUE(has(out, "grains 4\n")) << out;
  EXPECT_TRUE(has(out, "dropped: 1 grain touching the image border")) << out;
  const CsvTable g = read_csv_table(t / "g.csv");
  ASSERT_EQ(g.rows.size(), 4u);
  int merged = -1;
  for (std::size_t i = 0; i < g.rows.size(); ++i) {
    if (g.at(i, "merged") == 1) {
      EXPECT_EQ(merged, -1) << "one blob only";
      merged = static_cast<int>(i);
      EXPECT_NEAR(g.at(i, "cx"), 101.5, 0.5);
      // Two discs d = 23 apart, their lens neglected: area 2πr² in a hull of πr² + 2rd, and
      // second moments πr⁴/4 across, πr⁴/4 + πr²(d/2)² along, per disc; the pixels of
      // the neck add 2 % to the aspect ratio.
      const double d = 23;
      EXPECT_NEAR(g.at(i, "solidity"), 2 * M_PI * r * r / (M_PI * r * r + 2 * r * d), 0.02);
      EXPECT_NEAR(g.at(i, "aspect_ratio"), std::sqrt(1 + d * d / (r * r)), 0.08);
      continue;
    }
    // A traced disc of 12 pixels, its staircase smoothed (--index-smoothing 3): a disc to
    // a few %.
    EXPECT_NEAR(g.at(i, "area"), M_PI * r * r, 0.05 * M_PI * r * r) << i;
    EXPECT_GT(g.at(i, "circularity"), 0.98) << i;
    EXPECT_GT(g.at(i, "solidity"), 0.98) << i;
    EXPECT_GT(g.at(i, "sphericity"), 0.97) << i;
    EXPECT_GT(g.at(i, "roundness"), 0.95) << i;
    EXPECT_LT(g.at(i, "aspect_ratio"), 1.02) << i;
  }
  ASSERT_GE(merged, 0) << out;
  EXPECT_TRUE(has(out, fmt::format("1 flagged (grain {}), kept (column merged = 1)", merged))) << out;
  EXPECT_TRUE(has(out, "shape indices of 4 grains")) << out;

  // Left out on request: rows and statistics of the three discs only.
  ASSERT_EQ(run("analyze --image " + (t / "sand.pgm") + " --drop-merged --grains " + (t / "g3.csv"), out, t), 0) << out;
  EXPECT_TRUE(has(out, "grains 3\n")) << out;
  EXPECT_TRUE(has(out, "left out (--drop-merged)")) << out;
  EXPECT_EQ(read_csv_table(t / "g3.csv").rows.size(), 3u);
  EXPECT_TRUE(has(out, "shape indices of 3 grains")) << out;
}

// A disc 300 pixels across: one whole grain, whose staircase, long flats between steps,
// the smoothing takes out as it does a small disc's.
TEST(ShapeIndicesCli, AnalyzeImageMeasuresALargeDiscAsADisc) {
  TempDir t("shape_large");
  std::string out;
  write_text(t / "big.pgm", discs_pgm({{165, 165, 150}}, 330, 330));
  ASSERT_EQ(run("analyze --image " + (t / "big.pgm") + " --grains " + (t / "g.csv"), out, t), 0) << out;
  EXPECT_TRUE(has(out, "grains 1\n")) << out;
  EXPECT_TRUE(has(out, "dropped: 0 grains touching the image border")) << out;
  EXPECT_NEAR(read_csv_table(t / "g.csv").at(0, "sphericity"), 1.0, 0.01);
  EXPECT_NEAR(read_csv_table(t / "g.csv").at(0, "roundness"), 1.0, 0.02);
}

TEST(ShapeIndicesCli, AnImageOfBorderGrainsOnlyAndBadLimitsAreRefusedNamingThem) {
  TempDir t("shape_refused");
  std::string out;
  write_text(t / "edge.pgm", discs_pgm({{0, 30, 15}, {80, 60, 15}}, 81, 61));
  EXPECT_EQ(run("analyze --image " + (t / "edge.pgm"), out, t), 1) << out;
  EXPECT_TRUE(has(out, t / "edge.pgm" + ": no closed grain outlines found (2 grains touching the image border dropped)"))
      << out;
  write_text(t / "one.pgm", discs_pgm({{30, 30, 10}}, 61, 61));
  EXPECT_NE(run("analyze --image " + (t / "one.pgm") + " --merged-solidity 1.5", out, t), 0) << out;
  EXPECT_TRUE(has(out, "--merged-solidity")) << out;
  EXPECT_TRUE(has(out, "1.5")) << out;
  EXPECT_NE(run("analyze --image " + (t / "one.pgm") + " --merged-area 0.5", out, t), 0) << out;
  EXPECT_TRUE(has(out, "--merged-area")) << out;
  EXPECT_TRUE(has(out, "0.5")) << out;
}
