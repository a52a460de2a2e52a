// fourier_gen check: exact overlap detection (images included), the packing reader's
// validation, and the CLI catching an overlap injected on purpose.
#include "core/packing_reader.h"
#include "core/csv_table.h"
#include "fourier_gen/csv_io.h"
#include "core/overlap_check.h"
#include "packing_fixture.h"

#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

namespace fdem {
namespace {

using test::TempDir;

Polygon square(double x, double y, double h) { return {{x - h, y - h}, {x + h, y - h}, {x + h, y + h}, {x - h, y + h}}; }

TEST(FindOverlaps, DisjointTouchingCrossingContained) {
  EXPECT_TRUE(find_overlaps({square(1, 1, 0.5), square(3, 1, 0.5)}, 10, 10).empty());
  EXPECT_EQ(find_overlaps({square(1, 1, 0.5), square(2, 1, 0.5)}, 10, 10).size(), 1u);  // touching edges
  EXPECT_EQ(find_overlaps({square(1, 1, 0.5), square(1.9, 1.2, 0.5)}, 10, 10).size(), 1u);
  EXPECT_EQ(find_overlaps({square(5, 5, 2), square(5, 5, 0.1)}, 10, 10).size(), 1u);  // one inside the other
  // A gap of one ulp-scale amount is not an overlap: the decision is exact.
  const double x = 2.0;
  const double next = std::nextafter(x, 3.0);
  EXPECT_TRUE(find_overlaps({square(1.5, 1, 0.5), {{next, 0}, {3, 0}, {3, 2}, {next, 2}}}, 10, 10).empty());
  EXPECT_EQ(find_overlaps({square(1.5, 1, 0.5), {{x, 0}, {3, 0}, {3, 2}, {x, 2}}}, 10, 10).size(), 1u);
}

TEST(FindOverlaps, ThroughPeriodicImages) {
  // Far apart in the box, overlapping through the x boundary: b's image at −L meets a.
  const auto o = find_overlaps({square(9.8, 5, 0.5), square(0.1, 5.2, 0.5)}, 10, 10);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].a, 0);
  EXPECT_EQ(o[0].b, 1);
  EXPECT_EQ(o[0].kx, 1);
  EXPECT_EQ(o[0].ky, 0);
  // Same pair, b given unwrapped (outside the box) — the image offset follows.
  const auto o2 = find_overlaps({square(9.8, 5, 0.5), square(10.1, 5.2 - 20, 0.5)}, 10, 10);
  ASSERT_EQ(o2.size(), 1u);
  EXPECT_EQ(o2[0].ky, 2);
  // Diagonal corner image, and a grain wider than a tiny box meeting its own image.
  EXPECT_EQ(find_overlaps({square(0.1, 0.1, 0.3), square(9.9, 9.9, 0.3)}, 10, 10).size(), 1u);
  EXPECT_FALSE(find_overlaps({square(1, 1, 0.6)}, 1, 3).empty());
  EXPECT_TRUE(find_overlaps({square(1, 1, 0.4)}, 1, 3).empty());
}

TEST(FindOverlaps, ManyGrainsUseTheCellListLikeAllPairs) {
  // A 20x20 lattice of squares with gaps, then one square moved onto its neighbour.
  std::vector<Polygon> p;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) p.push_back(square(i + 0.5, j + 0.5, 0.45));
  EXPECT_TRUE(find_overlaps(p, 20, 20).empty());
  p[0] = square(19.95, 0.5, 0.45);  // across the box edge onto grain 380 at (19.5, 0.5)
  const auto o = find_overlaps(p, 20, 20);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].a, 0);
  EXPECT_EQ(o[0].b, 380);
}

// Writes a minimal valid packing folder with two grains (squares) and returns its path.
std::string two_grain_folder(const TempDir& tmp, const std::string& grains_extra_row = "") {
  std::filesystem::create_directories(tmp.path / "p");
  std::ofstream(tmp / "p/packing.json") << R"({"Lx": 1, "Ly": 1, "thickness": 1, "density": 2650, "n_grains": 2})";
  std::ofstream(tmp / "p/grains.csv") << "id,x,y,theta,r0,area,mass,inertia\n0,0.2,0.2,0,0.1,0.04,106,1\n1,0.6,0.6,0,0.1,0.04,106,1\n"
                                      << grains_extra_row;
  std::ofstream(tmp / "p/circles.csv") << "id,x,y,r\n0,0.2,0.2,0.1\n1,0.6,0.6,0.1\n";
  std::ofstream c(tmp / "p/contours.csv");
  c << "id,x,y\n";
  for (int id = 0; id < 2; ++id)
    for (const Vec2& v : square(0.2 + 0.4 * id, 0.2 + 0.4 * id, 0.1)) c << id << "," << v.x() << "," << v.y() << "\n";
  return tmp / "p";
}

void expect_read_error(const std::string& dir, const std::string& fragment) {
  try {
    read_packing(dir);
    FAIL() << "accepted; expected an error containing " << fragment;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(PackingReader, ValidFolderAndEachKindOfError) {
  {
    TempDir tmp("reader_ok");
    const Packing p = read_packing(two_grain_folder(tmp));
    ASSERT_EQ(p.grains.size(), 2u);
    EXPECT_DOUBLE_EQ(p.grains[1].x, 0.6);
    EXPECT_EQ(p.circles[1].size(), 1u);
    EXPECT_EQ(p.contours[0].size(), 4u);
  }
  {
    TempDir tmp("reader_n");
    expect_read_error(two_grain_folder(tmp, "2,0.5,0.5,0,0.1,0.04,106,1\n"), "grains.csv:4");
  }
  {
    TempDir tmp("reader_nan");
    const std::string d = two_grain_folder(tmp);
    std::ofstream(tmp / "p/grains.csv") << "id,x,y,theta,r0,area,mass,inertia\n0,0.2,0.2,0,0.1,0.04,106,1\n1,nan,0.6,0,0.1,0.04,106,1\n";
    expect_read_error(d, "grains.csv:3: column 'x': 'nan'");
  }
  {
    TempDir tmp("reader_circle");
    const std::string d = two_grain_folder(tmp);
    std::ofstream(tmp / "p/circles.csv") << "id,x,y,r\n0,0.2,0.2,0.1\n1,0.6,0.6,0.1\n7,0.6,0.6,0.1\n";
    expect_read_error(d, "circles.csv:4: id 7 is not a grain id");
  }
  {
    TempDir tmp("reader_outside");
    const std::string d = two_grain_folder(tmp);
    std::ofstream(tmp / "p/grains.csv") << "id,x,y,theta,r0,area,mass,inertia\n0,1.0,0.2,0,0.1,0.04,106,1\n1,0.6,0.6,0,0.1,0.04,106,1\n";
    expect_read_error(d, "outside [0,1)");
  }
  {
    TempDir tmp("reader_dup");
    const std::string d = two_grain_folder(tmp);
    std::ofstream(tmp / "p/grains.csv") << "id,x,y,theta,r0,area,mass,inertia\n0,0.2,0.2,0,0.1,0.04,106,1\n0,0.6,0.6,0,0.1,0.04,106,1\n";
    expect_read_error(d, "duplicate grain id 0");
  }
  // docs/reliability.md section 5: n_grains sized the tables before grains.csv was read
  // (1e8: 8 GB and a minute; 2^31 - 1: "std::bad_alloc"; 1e100: read as 0).
  for (const char* n : {"1e100", "2147483647", "100000000", "6"}) {
    TempDir tmp("reader_n_grains");
    const std::string d = two_grain_folder(tmp);
    std::ofstream(tmp / "p/packing.json")
        << R"({"Lx": 1, "Ly": 1, "thickness": 1, "density": 2650, "n_grains": )" << n << "}";
    const double v = std::stod(n);
    expect_read_error(d, fmt::format("packing.json: n_grains = {} is more than {} can hold (88 bytes, at most 5 rows)",
                                     v, tmp / "p/grains.csv"));
  }
  {
    TempDir tmp("reader_col");
    const std::string d = two_grain_folder(tmp);
    std::ofstream(tmp / "p/circles.csv") << "id,x,y\n0,0.2,0.2\n";
    expect_read_error(d, "missing column 'r'");
  }
}

TEST(CheckCli, PassesAGeneratedPackingAndFindsAnInjectedOverlap) {
  TempDir tmp("check_cli");
  std::string out;
  ASSERT_EQ(test::run_fourier_gen("pack --n 120 --d3 0.12 --seed 4 --out " + tmp / "p", out, tmp), 0) << out;
  ASSERT_EQ(test::run_fourier_gen("check " + tmp / "p" + " --json " + tmp / "ok.json", out, tmp), 0) << out;
  EXPECT_NE(out.find("overlapping pairs (exact, periodic images included): 0"), std::string::npos) << out;
  const auto ok = nlohmann::json::parse(test::slurp(tmp / "ok.json"));
  EXPECT_EQ(ok["n_grains"], 120);
  EXPECT_GT(ok["solid_fraction"].get<double>(), 0.6);
  EXPECT_GE(ok["r0"]["min"].get<double>(), 0.006 * (1 - 1e-12));
  EXPECT_LE(ok["r0"]["max"].get<double>(), 0.007);

  // Move grain 1 (contour and centroid) so that its centroid is 0.3 r0 from grain 0's:
  // both grains contain their centroids, so they overlap whatever their shapes.
  const Packing p = read_packing(tmp / "p");
  const PackingGrain &g0 = p.grains[0], &g1 = p.grains[1];
  const Vec2 target = Vec2(g0.x, g0.y) + Vec2(0.3 * g0.r0, 0);
  const Vec2 shift = target - Vec2(g1.x, g1.y);
  CsvTable grains = read_csv_table(tmp / "p/grains.csv"), contours = read_csv_table(tmp / "p/contours.csv");
  for (auto& row : grains.rows)
    if (row[0] == 1) {
      row[1] = std::fmod(target.x() + p.Lx, p.Lx);
      row[2] = std::fmod(target.y() + p.Ly, p.Ly);
    }
  for (auto& row : contours.rows)
    if (row[0] == 1) {
      row[1] += shift.x() + (std::fmod(target.x() + p.Lx, p.Lx) - target.x());
      row[2] += shift.y() + (std::fmod(target.y() + p.Ly, p.Ly) - target.y());
    }
  write_csv(tmp / "p/grains.csv", grains.header, grains.rows);
  write_csv(tmp / "p/contours.csv", contours.header, contours.rows);
  EXPECT_EQ(test::run_fourier_gen("check " + tmp / "p", out, tmp), 1) << out;
  EXPECT_NE(out.find("grains 0 and 1"), std::string::npos) << out;
}

}  // namespace
}  // namespace fdem

namespace fdem {
namespace {
TEST(CircleOverlaps, CountsOnlyDifferentGrainsAndImages) {
  // Grain 0: two overlapping circles (same grain, not counted); grain 1 overlaps grain 0
  // through the x boundary by 0.1.
  const auto o = circle_overlaps({{{0.5, 5}, {0.8, 5}}, {{9.6, 5}}}, {{0.5, 0.5}, {0.5}}, 10, 10);
  EXPECT_EQ(o.pairs, 1);
  EXPECT_NEAR(o.max_depth, 0.1, 1e-12);
  EXPECT_EQ(circle_overlaps({{{0.5, 5}}, {{9.4, 5}}}, {{0.5}, {0.5}}, 10, 10).pairs, 0);
}
}  // namespace
}  // namespace fdem
