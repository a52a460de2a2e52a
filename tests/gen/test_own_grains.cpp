// Issue 29, item 6, "own grains, safely": contours and images a user brings to
// fourier_gen cluster and analyze. A sparse star's cluster is refused, not accepted with
// a fifth of its area; a contour star-shaped about a point other than its centroid is
// analysed about that point; a C is refused naming its lines; ASCII PGM is read as the
// binary one; cluster --image clusters the traced grains. Every command runs under
// `timeout` in a temporary folder.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <fmt/format.h>

#include "core/csv_table.h"
#include "core/fourier_contour.h"
#include "core/grain_template_library.h"
#include "fourier_gen/csv_io.h"
#include "fourier_gen/grain_files.h"
#include "fourier_gen/image_contours.h"
#include "packing_fixture.h"
#include "../core/test_shapes.h"

using namespace fdem;
using fdem::test::slurp;
using fdem::test::write_text;
using fdem::test::TempDir;

namespace {

namespace fs = std::filesystem;

int run(const std::string& args, std::string& out, const TempDir& t) {
  return fdem::test::run_fourier_gen(args, out, t, 60);
}

// Each edge of `p` cut into `n` equal pieces: the same polygon with more vertices.
Polygon densified(const Polygon& p, int n) {
  Polygon out;
  for (std::size_t k = 0; k < p.size(); ++k)
    for (int s = 0; s < n; ++s) out.push_back(p[k] + (p[(k + 1) % p.size()] - p[k]) * (double(s) / n));
  return out;
}

Polygon scaled(Polygon p, double s) {
  for (Vec2& v : p) v *= s;
  return p;
}

// A five-pointed star of 10 vertices, tips at 10 mm, valleys at 4 mm.
Polygon star() { return fdem::test::star(0.01, 0.004); }

// Arms 10 mm long and 1 mm wide: star-shaped about the unit square at the corner only;
// the centroid (2.87, 2.87) mm lies outside the grain.
Polygon thin_l() { return scaled({{0, 0}, {10, 0}, {10, 1}, {1, 1}, {1, 10}, {0, 10}}, 1e-3); }

// A C: the gap's long edges, vertices 2-3 (y = 1 mm, inner side below) and 4-5
// (y = 2 mm, inner side above), face away from each other.
Polygon c_shape() { return scaled({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}}, 1e-3); }

bool inside(const Polygon& p, double x, double y) {
  bool in = false;
  for (std::size_t a = 0, b = p.size() - 1; a < p.size(); b = a++)
    if ((p[a].y() > y) != (p[b].y() > y) && x < p[b].x() + (y - p[b].y()) * (p[a].x() - p[b].x()) / (p[a].y() - p[b].y()))
      in = !in;
  return in;
}

// A W x H image of the grains (pixel centres at integer x, y; y up), bright on dark, as
// binary PGM (P5, maxval 255) or ASCII PGM (P2, maxval `maxval`, comments, CR LF lines).
std::string grain_pgm(const std::vector<Polygon>& grains, int W, int H, bool ascii, int maxval = 255) {
  std::string img = ascii ? fmt::format("P2\r\n# fourier_gen test\r\n{} {}\r\n# maxval follows\r\n{}\r\n", W, H, maxval)
                          : fmt::format("P5\n{} {}\n255\n", W, H);
  for (int row = 0; row < H; ++row) {
    for (int i = 0; i < W; ++i) {
      bool in = false;
      for (const Polygon& p : grains) in = in || inside(p, i, H - 1 - row);
      if (ascii) img += fmt::format("{}{}", i == 0 ? "" : " ", in ? maxval : 0);
      else img += static_cast<char>(in ? 255 : 0);
    }
    if (ascii) img += row % 7 == 3 ? " # a comment inside the pixels\r\n" : "\r\n";
  }
  return img;
}

std::vector<Polygon> three_grains() {
  SpectrumLaw law;
  law.d3 = 0.12;
  std::mt19937_64 rng(11);
  std::vector<Polygon> grains;
  for (int k = 0; k < 3; ++k) {
    Polygon p = grain_contour(random_grain_shape(spectrum_from_law(law), rng), 20.0);
    for (Vec2& v : p) v += Vec2(30.0 + 55.0 * k, 32.0);
    grains.push_back(p);
  }
  return grains;
}

}  // namespace

// Item 1: `cluster --in star.csv` of a 10-vertex star gave 5 circles covering 0.21 of it,
// Hausdorff 0.43 r0, exit 0 (a shape loss of 0.85, under pack's --max-shape-loss 1).
TEST(CliCluster, SparseStarIsRefusedNamingCoverageAndTheLimit) {
  TempDir t("own_star");
  std::string out;
  write_contour_csv(t / "star.csv", star());
  const std::string outputs = fmt::format(" --out {} --library {} --report {}", t / "c.csv", t / "lib.txt", t / "q.csv");
  EXPECT_EQ(run("cluster --in " + (t / "star.csv") + outputs, out, t), 1) << out;
  for (const std::string& says :
       {t / "star.csv" + " keeps too little of its shape in 5 ODEC circles: the circles cover 0.207 of its area, below "
                         "--min-coverage 0.80, and are 0.431 r0 from its contour (Hausdorff)",
        std::string("a shape loss of 0.85; lower --d-min (now 0.015) or --r-min (now 0.05) for more circles"),
        std::string("the midpoints of the contour's 10 edges: a contour with more vertices gets more circles"),
        std::string("--min-coverage and --max-shape-loss set the limits")})
    EXPECT_NE(out.find(says), std::string::npos) << says << "\n" << out;
  for (const char* f : {"c.csv", "lib.txt", "q.csv"}) EXPECT_FALSE(fs::exists(t / f)) << f;
  // The limit is the user's: lowered, the same cluster is written.
  ASSERT_EQ(run("cluster --in " + (t / "star.csv") + " --min-coverage 0.2" + outputs, out, t), 0) << out;
  EXPECT_EQ(read_circles_csv(t / "c.csv").size(), 5u);
  const CsvTable q = read_csv_table(t / "q.csv", {}, {"coverage", "shape_loss", "r0"});
  EXPECT_NEAR(q.rows[0][q.column("coverage")], 0.207, 5e-4);
  EXPECT_NEAR(q.rows[0][q.column("shape_loss")], 0.85, 5e-3);
  // The same star with each edge cut in 16: 40 circles over 95 % of it, accepted.
  write_contour_csv(t / "dense.csv", densified(star(), 16));
  ASSERT_EQ(run("cluster --in " + (t / "dense.csv") + " --report " + (t / "q.csv"), out, t), 0) << out;
  const CsvTable dense = read_csv_table(t / "q.csv", {}, {"coverage"});
  EXPECT_GT(dense.rows[0][dense.column("coverage")], 0.94);
  // pack's measure and wording, when asked for: the uncovered centre of the star counts.
  EXPECT_EQ(run("cluster --in " + (t / "dense.csv") + " --max-shape-loss 1", out, t), 1) << out;
  EXPECT_NE(out.find("a shape loss of 1.11 > --max-shape-loss 1.00"), std::string::npos) << out;
}

// Item 2: a contour whose centroid lies outside it was refused, "the ray ... misses the
// contour". It is star-shaped about its corner: analysed there, the centre reported;
// its rigid body stays that of the polygon, about the centroid.
TEST(CliAnalyze, ContourStarShapedAboutAPointOtherThanItsCentroid) {
  TempDir t("own_l");
  std::string out;
  write_contour_csv(t / "l.csv", thin_l());
  ASSERT_EQ(run("analyze --in " + (t / "l.csv") + " --out " + (t / "s.csv"), out, t), 0) << out;
  EXPECT_NE(out.find("centre 0.0005 0.0005"), std::string::npos) << out;
  EXPECT_NE(out.find("the area centroid 0.00286842"), std::string::npos) << out;
  EXPECT_EQ(read_csv_table(t / "s.csv", {}, {"n", "D", "phase"}).rows.size(), 65u);
  // A generated grain: about its centroid, as before.
  ASSERT_EQ(run("shape --d3 0.12 --seed 3 --out " + (t / "g.csv"), out, t), 0) << out;
  ASSERT_EQ(run("analyze --in " + (t / "g.csv"), out, t), 0) << out;
  EXPECT_NE(out.find("(the area centroid)"), std::string::npos) << out;

  // cluster: r0 from that descriptor; the template's mass, inertia and circles are about
  // the polygon's centroid, the circles CSV in the file's frame.
  write_contour_csv(t / "ld.csv", densified(thin_l(), 10));
  ASSERT_EQ(run("cluster --in " + (t / "ld.csv") + " --out " + (t / "c.csv") + " --library " + (t / "lib.txt"), out, t),
            0) << out;
  const PolygonProperties pp = polygon_properties(read_contour_csv(t / "ld.csv"));
  const auto lib = read_template_library(t / "lib.txt");
  ASSERT_EQ(lib.size(), 1u);
  EXPECT_NEAR(lib[0].body.mass, pp.area * 2650.0, 1e-12);
  EXPECT_NEAR(lib[0].body.inertia_zz, pp.polar_moment_centroid * 2650.0, 1e-15);
  const std::vector<Circle> circles = read_circles_csv(t / "c.csv");
  ASSERT_EQ(lib[0].circles.size(), circles.size());
  for (std::size_t k = 0; k < circles.size(); ++k)
    EXPECT_NEAR((lib[0].circles[k].c + pp.centroid - circles[k].c).norm(), 0.0, 1e-15) << k;
}

// Item 2: a C has no point that sees all of it: refused naming the file, the shape it
// needs, and the lines of the edges that face away from each other, in either order.
TEST(CliAnalyze, CShapedContourIsRefusedNamingFileLinesAndShape) {
  TempDir t("own_c");
  std::string out;
  write_contour_csv(t / "c.csv", c_shape());
  Polygon cw = c_shape();
  std::reverse(cw.begin(), cw.end());
  write_contour_csv(t / "cw.csv", cw);
  const std::string shape = ": not star-shaped: no interior point sees the whole contour";
  EXPECT_EQ(run("analyze --in " + (t / "c.csv") + " --out " + (t / "s.csv"), out, t), 1) << out;
  EXPECT_NE(out.find(t / "c.csv" + shape), std::string::npos) << out;
  EXPECT_NE(out.find("from line 4 (0.003, 0.001) to line 5 (0.001, 0.001) and from line 6 (0.001, 0.002) to line 7 "
                     "(0.003, 0.002)"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "s.csv"));
  EXPECT_EQ(run("analyze --in " + (t / "cw.csv"), out, t), 1) << out;
  EXPECT_NE(out.find("from line 7 (0.003, 0.001) to line 6 (0.001, 0.001) and from line 5 (0.001, 0.002) to line 4 "
                     "(0.003, 0.002)"), std::string::npos) << out;
  // cluster needs the descriptor only for its default r0: --r0 clusters any simple contour.
  EXPECT_EQ(run("cluster --in " + (t / "c.csv") + " --out " + (t / "k.csv"), out, t), 1) << out;
  EXPECT_NE(out.find(t / "c.csv" + shape), std::string::npos) << out;
  EXPECT_NE(out.find("give --r0 to cluster it without a descriptor"), std::string::npos) << out;
  write_contour_csv(t / "cd.csv", densified(c_shape(), 8));
  EXPECT_EQ(run("cluster --in " + (t / "cd.csv") + " --r0 0.0015 --out " + (t / "k.csv"), out, t), 0) << out;
  EXPECT_FALSE(read_circles_csv(t / "k.csv").empty());
}

// Item 3: ASCII PGM (P2), 8 or 16 bits, with comments (in the header and between the
// pixels) and CR LF lines, gives the grains of the same picture in binary PGM.
TEST(CliAnalyze, AsciiPgmReadsAsTheBinaryOne) {
  TempDir t("own_p2");
  std::string out;
  const std::vector<Polygon> grains = three_grains();
  write_text(t / "p5.pgm", grain_pgm(grains, 170, 64, false));
  write_text(t / "p2.pgm", grain_pgm(grains, 170, 64, true));
  write_text(t / "p2_16.pgm", grain_pgm(grains, 170, 64, true, 65535));
  ASSERT_EQ(run("analyze --image " + (t / "p5.pgm") + " --grains " + (t / "g5.csv"), out, t), 0) << out;
  for (const char* f : {"p2.pgm", "p2_16.pgm"}) {
    ASSERT_EQ(run("analyze --image " + (t / f) + " --grains " + (t / "g2.csv"), out, t), 0) << f << "\n" << out;
    EXPECT_EQ(slurp(t / "g2.csv"), slurp(t / "g5.csv")) << f;
  }
  EXPECT_EQ(read_csv_table(t / "g5.csv").rows.size(), 3u);
  const GreyImage g = read_ascii_pgm(t / "p2_16.pgm");
  EXPECT_EQ(g.width, 170);
  EXPECT_EQ(g.height, 64);
  EXPECT_EQ(g.maxval, 65535);
  EXPECT_EQ(g.value[32 * 170 + 30], 65535);  // the first grain's centre, y up
  EXPECT_EQ(g.value[0], 0);
}

TEST(CliAnalyze, BadAsciiPgmIsRefusedNamingLineAndValue) {
  TempDir t("own_p2_bad");
  std::string out;
  const std::vector<std::pair<std::string, std::string>> bad{
      {"P2\n2 2\n255\n0 0\n0 300\n", ":5: the pixel value of row 2, column 2 (from 1, top left) = 300 exceeds maxval 255"},
      {"P2\n2 2\n255\n0 0\n0 -1\n", ":5: the pixel value of row 2, column 2 (from 1, top left) must be a whole number 0..255, got '-1'"},
      {"P2\n# size\n2 2\n255\n0 zero\n0 1\n", ":5: the pixel value of row 1, column 2 (from 1, top left) must be a whole number"},
      {"P2\n2 2\n255\n0 0\n0 1 7\n", ":5: '7' after the last of the 2 x 2 pixel values"},
      {"P2\n2 2\n255\n0 0\n0    \n# no fourth value\n\n", ":8: the file ends where the pixel value of row 2, column 2"},
      {"P2\n2 2\n70000\n0 0 0 1\n", ":3: maxval = 70000 exceeds 65535"},
      {"P2\n2 2\n0\n0 0 0 0\n", ":3: maxval = 0 must be in 1..65535"},
      {"P2\n0 2\n255\n", ":2: width 0 and height 2 must be > 0"},
      {"P2\r2 x\r255\r0 0 0 0\r", ":2: height must be a whole number 0..999999999, got 'x'"},
      {"P2\n9000 9000\n255\n0 0 0 0\n", ":3: truncated: 9000 x 9000 pixels need at least 162000000 bytes of values, 9 are left"},
      {"P2\n20000 20000\n255\n0 0 0 0\n", ": 20000 x 20000 pixels exceed the limit of 1e+08 pixels"},
      {"P2", ":1: the file ends where width should be"},
  };
  for (std::size_t k = 0; k < bad.size(); ++k) {
    const std::string f = t / fmt::format("bad{}.pgm", k);
    write_text(f, bad[k].first);
    EXPECT_EQ(run("analyze --image " + f + " --out " + (t / "m.csv"), out, t), 1) << k << "\n" << out;
    EXPECT_NE(out.find(f + bad[k].second), std::string::npos) << k << "\n" << out;
    EXPECT_FALSE(fs::exists(t / "m.csv")) << k;
  }
}

// Item 4: cluster --image clusters each traced grain as cluster --in would its contour:
// the template library holds every grain, the traced outline's mass; --out, one grain's
// circles, needs an image of one grain; the image is never an output.
TEST(CliCluster, ImageGrainsAreClusteredDirectly) {
  TempDir t("own_image");
  std::string out;
  write_text(t / "three.pgm", grain_pgm(three_grains(), 170, 64, true));
  const std::string opts = " --pixel-size 1e-4";
  ASSERT_EQ(run("cluster --image " + (t / "three.pgm") + opts + " --library " + (t / "lib.txt") + " --report " +
                    (t / "q.csv"), out, t), 0) << out;
  ASSERT_EQ(run("analyze --image " + (t / "three.pgm") + opts + " --grains " + (t / "g.csv"), out, t), 0) << out;
  const auto lib = read_template_library(t / "lib.txt");
  const CsvTable g = read_csv_table(t / "g.csv", {}, {"r0", "area"});
  const CsvTable q = read_csv_table(t / "q.csv", {}, {"coverage", "r0"});
  ASSERT_EQ(lib.size(), 3u);
  ASSERT_EQ(q.rows.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(lib[k].body.mass, g.rows[k][g.column("area")] * 2650.0, 1e-9) << k;
    EXPECT_DOUBLE_EQ(q.rows[k][q.column("r0")], g.rows[k][g.column("r0")]) << k;
    EXPECT_GT(q.rows[k][q.column("coverage")], 0.98) << k;
  }
  EXPECT_EQ(run("cluster --image " + (t / "three.pgm") + opts + " --out " + (t / "c.csv"), out, t), 1) << out;
  EXPECT_NE(out.find(t / "three.pgm" + ": 3 grains traced; --out writes one grain's circles: use --library"),
            std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "c.csv"));
  write_text(t / "one.pgm", grain_pgm({three_grains()[1]}, 170, 64, false));
  ASSERT_EQ(run("cluster --image " + (t / "one.pgm") + opts + " --out " + (t / "c.csv"), out, t), 0) << out;
  EXPECT_GE(read_circles_csv(t / "c.csv").size(), 10u);
  const std::string before = slurp(t / "one.pgm");
  EXPECT_NE(run("cluster --image " + (t / "one.pgm") + " --report " + (t / "one.pgm"), out, t), 0);
  EXPECT_NE(out.find("one.pgm"), std::string::npos) << out;
  EXPECT_EQ(slurp(t / "one.pgm"), before);
  // A C-shaped grain in an image is named by its number and centroid.
  Polygon c = densified(scaled(c_shape(), 1e4), 4);
  for (Vec2& v : c) v += Vec2(10.0, 10.0);
  write_text(t / "c.pgm", grain_pgm({c}, 60, 60, false));
  EXPECT_EQ(run("cluster --image " + (t / "c.pgm") + " --library " + (t / "lib.txt"), out, t), 1) << out;
  EXPECT_NE(out.find(t / "c.pgm" + ": grain 0 (centroid ("), std::string::npos) << out;
  EXPECT_NE(out.find("not star-shaped: no interior point sees the whole contour"), std::string::npos) << out;
}
