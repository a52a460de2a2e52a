// Issue 30, item 4: pack --match ROWS.csv, a packing whose grains follow the per-grain
// descriptor distribution of traced grains (analyze --image --grains), with a two-sample
// KS test per descriptor and for the relative size in its report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/csv_table.h"
#include "core/fourier_analysis.h"
#include "core/fourier_contour.h"
#include "core/packing_reader.h"
#include "core/polygon.h"
#include "core/two_sample_ks.h"
#include "packing_fixture.h"

using namespace fdem;
using fdem::test::slurp;
using fdem::test::TempDir;
using fdem::test::write_text;

namespace {

int run(const std::string& args, std::string& out, const TempDir& t) { return fdem::test::run_fourier_gen(args, out, t, 900); }

bool has(const std::string& out, const std::string& what) { return out.find(what) != std::string::npos; }

// A W x H binary PGM (P5) of bright grains on black, pixel centres at integer x, y (y up).
std::string grains_pgm(const std::vector<Polygon>& grains, int W, int H) {
  std::string px(static_cast<std::size_t>(W) * H, '\0');
  for (const Polygon& g : grains) {
    Vec2 lo = g[0], hi = g[0];  // only the pixels of the grain's bounding box can be inside it
    for (const Vec2& v : g) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    for (int y = std::max(0, int(std::floor(lo.y()))); y <= std::min(H - 1, int(std::ceil(hi.y()))); ++y)
      for (int x = std::max(0, int(std::floor(lo.x()))); x <= std::min(W - 1, int(std::ceil(hi.x()))); ++x)
        if (polygon_contains(g, Vec2(x, y))) px[static_cast<std::size_t>(H - 1 - y) * W + x] = static_cast<char>(255);
  }
  return fmt::format("P5\n{} {}\n255\n", W, H) + px;
}

// The source population: D2 = 0.05, D3 = 0.08, D8 = 0.01 (the law of docs/method.md
// §2.2), r0 uniform in [18, 24] pixels, one grain per 64-pixel cell of a grid: r(θ) ≤
// 1.32 r0 < 32 pixels, so that no two touch and none touches the border.
constexpr double kSourceD2 = 0.05, kSourceD3 = 0.08;
std::vector<Polygon> source_grains(int side, std::uint64_t seed) {
  SpectrumLaw law;
  law.d2 = kSourceD2;
  law.d3 = kSourceD3;
  law.d8 = 0.01;
  const Spectrum s = spectrum_from_law(law);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> r0(18.0, 24.0);
  std::vector<Polygon> grains;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      Polygon g = grain_contour(random_grain_shape(s, rng), r0(rng), 512);
      for (Vec2& v : g) v += Vec2(32.0 + 64.0 * i, 32.0 + 64.0 * j);
      grains.push_back(std::move(g));
    }
  return grains;
}

const nlohmann::json& test_of(const nlohmann::json& meta, const std::string& quantity) {
  for (const nlohmann::json& t : meta["match"]["ks"])
    if (t["quantity"] == quantity) return t;
  throw std::runtime_error("no KS test of " + quantity);
}

// A rows file as analyze --image --grains writes it, of the given D2..D8 per row.
std::string rows_csv(const std::vector<std::vector<double>>& d2_to_d8, const std::vector<int>& merged = {}) {
  std::string csv = "grain,r0,area,cx,cy,D1,D2,D3,D4,D5,D6,D7,D8,centre_x,centre_y,merged\n";
  for (std::size_t k = 0; k < d2_to_d8.size(); ++k)
    csv += fmt::format("{},{},1,0,0,0.001,{},0,0,{}\n", k, 20 + k % 5, fmt::join(d2_to_d8[k], ","),
                       merged.empty() ? 0 : merged[k]);
  return csv;
}

// The CSV without its column `k` (from 0).
std::string without_column(const std::string& csv, int k) {
  std::string out;
  for (CsvLineCursor c(csv); c.next();) {
    std::vector<std::string> fields = split_csv_fields(c.line);
    fields.erase(fields.begin() + k);
    out += fmt::format("{}\n", fmt::join(fields, ","));
  }
  return out;
}

// D2 = 0.04 and D_n = D3 (3/n)^2 for n = 3..8, each row's D3 and D2 jittered by ±10 %.
std::vector<double> law_row(double d3, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> jitter(0.9, 1.1);
  std::vector<double> row{0.04 * jitter(rng)};
  const double d = d3 * jitter(rng);
  for (int n = 3; n <= 8; ++n) row.push_back(d * 9.0 / (n * n));
  return row;
}

}  // namespace

// 144 grains of one known spectrum, traced from an image, then matched by 150 generated
// grains: the image's descriptors are recovered, and no KS test of D2..D8 rejects.
TEST(PackMatch, RecoversTheDescriptorsOfAnImageOfKnownGrains) {
  TempDir t("pack_match_image");
  std::string out;
  const int side = 12;
  write_text(t / "sand.pgm", grains_pgm(source_grains(side, 7), 64 * side, 64 * side));
  ASSERT_EQ(run("analyze --image " + (t / "sand.pgm") + " --nmax 16 --grains " + (t / "rows.csv"), out, t), 0) << out;
  ASSERT_TRUE(has(out, fmt::format("grains {}\n", side * side))) << out;
  const CsvTable rows = read_csv_table(t / "rows.csv");

  ASSERT_EQ(run("pack --match " + (t / "rows.csv") + " --n 150 --seed 5 --out " + (t / "pk"), out, t), 0) << out;
  EXPECT_TRUE(has(out, fmt::format("matched to {}: 144 rows (0 merged left out), D2..D16", t / "rows.csv"))) << out;
  const nlohmann::json meta = nlohmann::json::parse(slurp(t / "pk/packing.json"));
  std::cout << out;
  for (int n = 2; n <= 8; ++n) {
    const nlohmann::json& ks = test_of(meta, fmt::format("D{}", n));
    EXPECT_EQ(ks["n"], 144);
    EXPECT_EQ(ks["m"], 150);
    EXPECT_FALSE(ks["rejects_at_5_percent"].get<bool>()) << ks.dump();
    EXPECT_GE(ks["p_value"].get<double>(), 0.05) << ks.dump();
  }
  // The traced D3 of the image's grains and of the packing's (both about their centroid,
  // 128 angles) recover the source's 0.08 to within 5 % (measured: 0.0800 both, D2
  // 0.0504 and 0.0505 for 0.05), the outlines' pixel steps at r0 ≈ 20 pixels included.
  for (const char* mode : {"D2", "D3"}) {
    const nlohmann::json& ks = test_of(meta, mode);
    const double source = mode == std::string("D2") ? kSourceD2 : kSourceD3;
    EXPECT_NEAR(ks["mean_rows"].get<double>(), source, 0.05 * source) << ks.dump();
    EXPECT_NEAR(ks["mean_generated"].get<double>(), source, 0.05 * source) << ks.dump();
  }

  // The radius range is 6.5 mm × the rows' r0 / mean r0 range, the packing inside it.
  std::vector<double> r0 = rows.column_values("r0");
  double mean = 0;
  for (double r : r0) mean += r / r0.size();
  const auto [lo, hi] = std::minmax_element(r0.begin(), r0.end());
  EXPECT_NEAR(meta["generator"]["radius_min"].get<double>(), 6.5e-3 * *lo / mean, 1e-12);
  EXPECT_NEAR(meta["generator"]["radius_max"].get<double>(), 6.5e-3 * *hi / mean, 1e-12);
  const CsvTable grains = read_csv_table(t / "pk/grains.csv");
  for (double r : grains.column_values("r0")) {
    EXPECT_GE(r, 6.5e-3 * *lo / mean * (1 - 1e-9));
    EXPECT_LE(r, 6.5e-3 * *hi / mean * (1 + 1e-9));
  }
  EXPECT_EQ(meta["spectrum"]["source"], "match");
  EXPECT_EQ(meta["match"]["rows_used"], 144);
}

// Rows of two populations, D3 about 0.03 and about 0.16: the matched packing is bimodal
// like them (KS does not reject), a packing of one spectrum at their mean is not (KS
// rejects); the same seed gives the same packing, another seed another.
TEST(PackMatch, ATwoPopulationRowsFileGivesABimodalPacking) {
  TempDir t("pack_match_bimodal");
  std::string out;
  std::mt19937_64 rng(3);
  std::vector<std::vector<double>> d;
  for (int k = 0; k < 120; ++k) d.push_back(law_row(k % 2 == 0 ? 0.03 : 0.16, rng));
  write_text(t / "rows.csv", rows_csv(d));
  ASSERT_EQ(run("pack --match " + (t / "rows.csv") + " --n 120 --seed 2 --out " + (t / "pk"), out, t), 0) << out;
  std::cout << out;
  const nlohmann::json meta = nlohmann::json::parse(slurp(t / "pk/packing.json"));
  for (int n = 2; n <= 8; ++n)
    EXPECT_FALSE(test_of(meta, fmt::format("D{}", n))["rejects_at_5_percent"].get<bool>()) << n;
  // Two modes: hardly a grain between them, about half on either side.
  const Packing matched = read_packing(t / "pk", {/*contours=*/true});
  const auto traced_d3 = [](const Packing& p) {
    std::vector<double> v;
    for (const Polygon& c : p.contours) v.push_back(analyze_contour(c, 128, 8).shape.spectrum.D[3]);
    return v;
  };
  const std::vector<double> generated = traced_d3(matched);
  const auto between = [&](double a, double b) {
    return std::count_if(generated.begin(), generated.end(), [&](double x) { return x > a && x < b; });
  };
  EXPECT_LE(between(0.05, 0.12), 6);
  EXPECT_GE(between(0.0, 0.05), 40);
  EXPECT_GE(between(0.12, 1.0), 40);

  // One spectrum at the rows' mean: every grain's D3 is about 0.095, which the rows are not.
  std::string spectrum = "0 1\n1 0\n";
  for (int n = 2; n <= 8; ++n) {
    double mean = 0;
    for (const auto& row : d) mean += row[n - 2] / d.size();
    spectrum += fmt::format("{} {}\n", n, mean);
  }
  write_text(t / "mean.txt", spectrum);
  ASSERT_EQ(run("pack --spectrum " + (t / "mean.txt") + " --nmax 8 --n 120 --seed 2 --out " + (t / "single"), out, t), 0)
      << out;
  std::vector<double> rows_d3;
  for (const auto& row : d) rows_d3.push_back(row[1]);
  const KsResult single = two_sample_ks(rows_d3, traced_d3(read_packing(t / "single", {true})));
  std::cout << fmt::format("one spectrum at the rows' mean, D3 against the rows: D {:.4f} p {:.3g}\n", single.statistic,
                           single.p_value);
  EXPECT_TRUE(single.rejects(0.05)) << single.statistic << " " << single.p_value;
  EXPECT_GT(single.statistic, 0.4);
  const KsResult against_matched = two_sample_ks(rows_d3, generated);
  EXPECT_FALSE(against_matched.rejects(0.05)) << against_matched.statistic << " " << against_matched.p_value;

  ASSERT_EQ(run("pack --match " + (t / "rows.csv") + " --n 120 --seed 2 --out " + (t / "again"), out, t), 0) << out;
  EXPECT_EQ(slurp(t / "again/contours.csv"), slurp(t / "pk/contours.csv"));
  EXPECT_EQ(slurp(t / "again/grains.csv"), slurp(t / "pk/grains.csv"));
  ASSERT_EQ(run("pack --match " + (t / "rows.csv") + " --n 120 --seed 9 --out " + (t / "other"), out, t), 0) << out;
  EXPECT_NE(slurp(t / "other/contours.csv"), slurp(t / "pk/contours.csv"));
}

// The grains' D_1 is solved so that each centroid is its polar centre: measured about the
// centroid, as analyze measures the rows, a grain gives back its drawn spectrum to
// round-off (with D_1 = 0 these D_2..D_8 move by up to 8e-3, median 2e-4).
TEST(PackMatch, EveryGrainMeasuredAboutItsCentroidGivesBackItsSpectrum) {
  std::mt19937_64 rng(4);
  PackParams p = fdem::test::small_pack(30, 0.0, 6);
  for (int i = 0; i < p.n; ++i) {
    Spectrum s;
    s.D = {1.0, 0.0};
    for (double d : law_row(i % 2 == 0 ? 0.05 : 0.15, rng)) s.D.push_back(d);
    p.grain_spectra.push_back(s);
  }
  p.polar_centre_at_centroid = true;
  const PackedSample sample = generate_packing(p);
  for (int i = 0; i < p.n; ++i) {
    const ContourAnalysis a = analyze_contour(sample.grains[i].frame_contour, 128, 8);
    for (int n = 2; n <= 8; ++n) EXPECT_NEAR(a.shape.spectrum.D[n], p.grain_spectra[i].D[n], 1e-9) << i << " D" << n;
  }
}

// A D_n every row shares (here D8 = 0.01) is one value on both sides: the grains' copies,
// equal to round-off, do not make a KS step.
TEST(PackMatch, AModeEveryRowSharesIsOneValueOnBothSides) {
  TempDir t("pack_match_shared");
  std::string out;
  std::mt19937_64 rng(5);
  std::vector<std::vector<double>> d;
  for (int k = 0; k < 40; ++k) {
    d.push_back(law_row(0.1, rng));
    d.back().back() = 0.01;
  }
  write_text(t / "rows.csv", rows_csv(d));
  ASSERT_EQ(run("pack --match " + (t / "rows.csv") + " --n 40 --seed 3 --out " + (t / "pk"), out, t), 0) << out;
  const nlohmann::json meta = nlohmann::json::parse(slurp(t / "pk/packing.json"));
  EXPECT_EQ(test_of(meta, "D8")["statistic"].get<double>(), 0.0) << test_of(meta, "D8").dump();
  EXPECT_NEAR(test_of(meta, "D8")["mean_generated"].get<double>(), 0.01, 1e-9);
}

TEST(PackMatch, RefusesBadRowsNamingFileLineAndValue) {
  TempDir t("pack_match_refusals");
  std::string out;
  std::mt19937_64 rng(1);
  std::vector<std::vector<double>> good{law_row(0.1, rng), law_row(0.1, rng), law_row(0.1, rng)};
  const auto refused = [&](const std::string& name, const std::string& csv, const std::string& message) {
    write_text(t / name, csv);
    EXPECT_EQ(run("pack --match " + (t / name) + " --n 10 --out " + (t / "pk"), out, t), 1) << name << "\n" << out;
    EXPECT_TRUE(has(out, message)) << name << ": wanted '" << message << "'\n" << out;
  };

  EXPECT_NE(run("pack --match " + (t / "nosuch.csv") + " --n 10 --out " + (t / "pk"), out, t), 0);
  EXPECT_TRUE(has(out, t / "nosuch.csv")) << out;

  refused("merged.csv", rows_csv(good, {1, 1, 1}), t / "merged.csv" + ": no usable row: 3 rows, 3 of them merged = 1");
  refused("no_d5.csv", without_column(rows_csv(good), 9), t / "no_d5.csv" + ":1: missing column 'D5' (the D columns run to D8)");

  std::vector<std::vector<double>> bad = good;
  bad[1][2] = std::nan("");  // D4 of grain 1, line 3
  refused("nan.csv", rows_csv(bad), t / "nan.csv" + ":3: grain 1: D4 = nan must be a finite number >= 0");
  bad = good;
  bad[2][4] = -0.01;  // D6 of grain 2, line 4
  refused("negative.csv", rows_csv(bad), t / "negative.csv" + ":4: grain 2: D6 = -0.01 must be a finite number >= 0");
  bad = good;
  bad[2][0] = 0.6;  // D2 of grain 2: with D3..D8 the sum exceeds 1
  bad[2][1] = 0.5;
  refused("sum.csv", rows_csv(bad), t / "sum.csv" + ":4: grain 2: spectrum refused: D2 0.6 + D3 0.5 + ");
  EXPECT_TRUE(has(out, "a sum of amplitudes >= 1")) << out;
  std::string short_rows = "grain,r0,D1,D2,D3,D4,merged\n0,20,0,0.1,0.1,0.05,0\n";
  refused("short.csv", short_rows, t / "short.csv" + ":1: the D columns end at D4: --match needs D2..D8 at least");
  std::string long_rows = "grain,r0,merged";
  for (int n = 1; n <= 65; ++n) long_rows += fmt::format(",D{}", n);
  long_rows += "\n0,20,0";
  for (int n = 1; n <= 65; ++n) long_rows += ",0.001";
  long_rows += "\n";
  refused("long.csv", long_rows, t / "long.csv" + ":1: the D columns run to D65: pack takes n_max <= 64");

  EXPECT_NE(run("pack --n 10 --out " + (t / "pk"), out, t), 0);
  EXPECT_TRUE(has(out, "--d3, --sand, --spectrum or --match is required")) << out;

  write_text(t / "rows.csv", rows_csv(good));
  write_text(t / "s.txt", "3 0.1\n");
  // CLI11 names the pair in the order it meets them.
  const std::vector<std::string> others{"--d3 0.1", "--sand toyoura", "--spectrum " + (t / "s.txt"), "--radius-min 0.005"};
  for (const std::string& other : others) {
    EXPECT_NE(run("pack --match " + (t / "rows.csv") + " " + other + " --n 10 --out " + (t / "pk"), out, t), 0) << other;
    const std::string name = other.substr(0, other.find(' '));
    EXPECT_TRUE(has(out, name + " excludes --match") || has(out, "--match excludes " + name)) << other << "\n" << out;
  }
}
