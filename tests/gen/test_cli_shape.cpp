// fourier_gen shape / cluster / analyze / figure through the executable: outputs, clear
// errors with no output file, byte-identical reruns.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include <fmt/format.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include "core/fourier_analysis.h"
#include "core/fourier_contour.h"
#include "core/grain_template_library.h"
#include "core/csv_table.h"
#include "fourier_gen/grain_files.h"
#include "packing_fixture.h"

using namespace fdem;
using fdem::test::TempDir;
using fdem::test::slurp;

namespace {
int run(const std::string& args, std::string& out, const TempDir& t) { return fdem::test::run_fourier_gen(args, out, t); }
bool exists(const std::string& p) { return std::filesystem::exists(p); }
}  // namespace

TEST(CliShape, WritesCentredContourAndIsReproducible) {
  TempDir t("cli_shape");
  std::string out;
  ASSERT_EQ(run("shape --d3 0.12 --seed 7 --r0 0.0065 --out " + (t / "a.csv"), out, t), 0) << out;
  ASSERT_EQ(run("shape --d3 0.12 --seed 7 --r0 0.0065 --out " + (t / "b.csv"), out, t), 0) << out;
  ASSERT_EQ(run("shape --d3 0.12 --seed 8 --r0 0.0065 --out " + (t / "c.csv"), out, t), 0) << out;
  EXPECT_EQ(slurp(t / "a.csv"), slurp(t / "b.csv"));
  EXPECT_NE(slurp(t / "a.csv"), slurp(t / "c.csv"));
  EXPECT_EQ(slurp(t / "a.csv").substr(0, 4), "x,y\n");
  const Polygon p = read_contour_csv(t / "a.csv");
  EXPECT_EQ(p.size(), 128u);
  const PolygonProperties pp = polygon_properties(p);
  EXPECT_LT(pp.centroid.norm(), 1e-15);
  const ContourAnalysis a = analyze_contour(p);
  EXPECT_NEAR(a.r0, 0.0065, 2e-5);
  EXPECT_NEAR(a.shape.spectrum.D[3], 0.12, 0.01);
}

TEST(CliShape, ErrorsLeaveNoOutput) {
  TempDir t("cli_err");
  std::string out;
  const std::string o = t / "out.csv";
  { std::ofstream(t / "bad_spectrum.txt") << "0 1\n2 1.4\n"; }
  EXPECT_NE(run("shape --spectrum " + (t / "bad_spectrum.txt") + " --out " + o, out, t), 0);
  EXPECT_NE(out.find("spectrum refused: D2 1.4 ="), std::string::npos) << out;
  { std::ofstream(t / "malformed.txt") << "3 0.1\n4 zero\n"; }
  EXPECT_NE(run("shape --spectrum " + (t / "malformed.txt") + " --out " + o, out, t), 0);
  EXPECT_NE(out.find("malformed.txt:2:"), std::string::npos) << out;
  for (const std::string& bad : std::vector<std::string>{"shape --d3 1.5", "shape --d3 0.1 --points 4", "shape --d3 0.1 --r0 -1",
                                 "shape --d3 0.1 --spectrum " + (t / "malformed.txt"), "shape --d2 0.1"}) {
    EXPECT_NE(run(bad + " --out " + o, out, t), 0) << bad;
    EXPECT_FALSE(out.empty()) << bad;
  }
  ASSERT_EQ(run("shape --d3 0.12 --out " + (t / "g.csv"), out, t), 0) << out;
  for (const std::string& bad : std::vector<std::string>{"--d-min -0.1", "--p-max 1.5", "--r-min 5"}) {
    EXPECT_NE(run("cluster --in " + (t / "g.csv") + " " + bad + " --out " + o, out, t), 0) << bad;
    EXPECT_NE(out.find("ODEC"), std::string::npos) << out;
  }
  { std::ofstream(t / "broken.csv") << "x,y\n0,0\n1,oops\n"; }
  EXPECT_NE(run("cluster --in " + (t / "broken.csv") + " --out " + o, out, t), 0);
  EXPECT_NE(out.find("broken.csv:3:"), std::string::npos) << out;
  EXPECT_FALSE(exists(o));
  EXPECT_FALSE(exists(t / "out.csv.tmp"));
}

TEST(CliCluster, CirclesTemplatesAndLibrary) {
  TempDir t("cli_cluster");
  std::string out;
  ASSERT_EQ(run("shape --d3 0.12 --seed 7 --r0 0.0065 --out " + (t / "grain.csv"), out, t), 0) << out;
  for (const char* tag : {"1", "2"})
    ASSERT_EQ(run("cluster --in " + (t / "grain.csv") + " --out " + (t / (std::string("c") + tag + ".csv")) + " --liggghts " +
                      (t / (std::string("tpl") + tag)) + " --library " + (t / (std::string("lib") + tag + ".txt")),
                  out, t), 0) << out;
  EXPECT_NE(out.find("coverage"), std::string::npos);
  for (const char* f : {"c%.csv", "tpl%.spheres", "tpl%.fix", "lib%.txt"}) {
    std::string a(f), b(f);
    a.replace(a.find('%'), 1, "1");
    b.replace(b.find('%'), 1, "2");
    std::string sb = slurp(t / b);
    for (auto at = sb.find("tpl2"); at != std::string::npos; at = sb.find("tpl2")) sb.replace(at, 4, "tpl1");
    EXPECT_EQ(slurp(t / a), sb) << f;  // identical but for the spheres file named in tpl.fix
  }
  const auto circles = read_circles_csv(t / "c1.csv");
  EXPECT_EQ(slurp(t / "c1.csv").substr(0, 6), "x,y,r\n");
  EXPECT_GE(circles.size(), 3u);
  EXPECT_LE(circles.size(), 20u);
  const auto lib = read_template_library(t / "lib1.txt");
  ASSERT_EQ(lib.size(), 1u);
  const Polygon g = read_contour_csv(t / "grain.csv");
  const PolygonProperties pp = polygon_properties(g);
  EXPECT_NEAR(lib[0].body.mass, pp.area * 1.0 * 2650.0, 1e-12);
  EXPECT_NEAR(lib[0].body.inertia_zz, pp.polar_moment_centroid * 2650.0, 1e-15);
  ASSERT_EQ(lib[0].circles.size(), circles.size());
  // Stock LIGGGHTS files: "x y 0 r" lines, and the fix line with the contour's mass.
  std::ifstream sp(t / "tpl1.spheres");
  double x, y, z, r;
  std::size_t n = 0;
  while (sp >> x >> y >> z >> r) {
    EXPECT_EQ(z, 0.0);
    EXPECT_DOUBLE_EQ(r, circles[n].r);
    ++n;
  }
  EXPECT_EQ(n, circles.size());
  const std::string fix = slurp(t / "tpl1.fix");
  EXPECT_NE(fix.find("particletemplate/multisphere"), std::string::npos);
  EXPECT_NE(fix.find(fmt::format("nspheres {} ", circles.size())), std::string::npos);
  EXPECT_NE(fix.find(fmt::format("mass {} ", lib[0].body.mass)), std::string::npos);
  EXPECT_NE(fix.find("fflag on on off tflag off off on"), std::string::npos);
}

TEST(CliAnalyze, ContourAndImage) {
  TempDir t("cli_analyze");
  std::string out;
  ASSERT_EQ(run("shape --d3 0.12 --seed 3 --out " + (t / "g.csv"), out, t), 0) << out;
  ASSERT_EQ(run("analyze --in " + (t / "g.csv") + " --out " + (t / "s.csv") + " --spectrum-out " + (t / "s.txt"), out, t), 0) << out;
  const CsvTable s = read_csv_table(t / "s.csv", {}, {"n", "D", "phase"});
  EXPECT_NEAR(s.rows[3][1], 0.12, 0.01);
  // The spectrum file feeds back into shape.
  EXPECT_EQ(run("shape --spectrum " + (t / "s.txt") + " --out " + (t / "g2.csv"), out, t), 0) << out;

  // A binary image of three D3 = 0.12 grains (r0 = 45 px) and one grain cut by the border.
  const int W = 400, H = 140;
  vtkNew<vtkImageData> img;
  img->SetDimensions(W, H, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  std::vector<Polygon> grains;
  SpectrumLaw law;
  law.d3 = 0.12;
  std::mt19937_64 rng(11);
  for (int k = 0; k < 4; ++k) {
    Polygon p = grain_contour(random_grain_shape(spectrum_from_law(law), rng), 45.0);
    for (Vec2& v : p) v += Vec2(70.0 + 125.0 * k, 70.0);
    grains.push_back(p);
  }
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      bool in = false;
      for (const Polygon& p : grains)
        for (std::size_t a = 0, b = p.size() - 1; a < p.size(); b = a++)
          if ((p[a].y() > j) != (p[b].y() > j) && i < p[b].x() + (j - p[b].y()) * (p[a].x() - p[b].x()) / (p[a].y() - p[b].y()))
            in = !in;
      *static_cast<unsigned char*>(img->GetScalarPointer(i, j, 0)) = in ? 255 : 0;
    }
  vtkNew<vtkPNGWriter> w;
  w->SetFileName((t / "grains.png").c_str());
  w->SetInputData(img);
  w->Write();
  ASSERT_EQ(run("analyze --image " + (t / "grains.png") + " --out " + (t / "m.csv") + " --grains " + (t / "each.csv"), out, t), 0) << out;
  const CsvTable each = read_csv_table(t / "each.csv", {}, {"grain", "r0", "D3"});
  ASSERT_EQ(each.rows.size(), 3u) << "the fourth grain touches the border and must be skipped";
  const CsvTable m = read_csv_table(t / "m.csv", {}, {"n", "mean", "std"});
  // Pixel outlines of a 45 px grain: D3 within 0.01 of the truth; 3 grains share D3.
  EXPECT_NEAR(m.rows[3][1], 0.12, 0.01);
  EXPECT_LT(m.rows[3][2], 0.01);
  EXPECT_NEAR(each.rows[0][each.column("r0")], 45.0, 1.5);
  std::ofstream(t / "bad.png") << "not a png";
  EXPECT_NE(run("analyze --image " + (t / "bad.png") + " --out " + (t / "x.csv"), out, t), 0);
  EXPECT_FALSE(exists(t / "x.csv"));
}

TEST(CliFigure, PngAndVtp) {
  TempDir t("cli_figure");
  std::string out;
  ASSERT_EQ(run("figure --out-dir " + (t / "fig"), out, t), 0) << out;
  const std::string png = slurp(t / "fig/figure2.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const std::string vtp = slurp(t / "fig/figure2_circles.vtp");
  EXPECT_NE(vtp.find("<PolyData>"), std::string::npos);
  EXPECT_NE(vtp.find("Name=\"radius\""), std::string::npos);
  // The disc panel has exactly one circle: 4 grains → NumberOfLines counts > 4.
  EXPECT_NE(slurp(t / "fig/figure2_contours.vtp").find("NumberOfLines=\"4\""), std::string::npos);
}
