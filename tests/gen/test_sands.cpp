// Sand presets (fourier_gen/data/sands.json, docs/sand_presets.md): every preset and its source,
// the fitted β1 of the listing, name matching, `fourier_gen sands`, --sand on shape and
// pack with its overrides, and the data file of an installed prefix.
#include "core/fourier_analysis.h"
#include "fourier_gen/grain_files.h"
#include "fourier_gen/sand_presets.h"
#include "packing_fixture.h"

#include "../core/error_of.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace fdem {
namespace {

using test::slurp;
using test::TempDir;
namespace fs = std::filesystem;

struct Published {
  const char* name;
  std::array<double, 7> D;  // D2..D8
  const char* who;
};

// The issue's table, read from Mollon & Zhao's Packing2D spectrum files.
const std::array<Published, 9> kPublished{{
    {"Toyoura", {.140, .100, .056, .036, .027, .020, .018}, "Das (2007)"},
    {"Daytona", {.168, .079, .052, .038, .030, .019, .018}, "Das (2007)"},
    {"Kahala", {.167, .081, .049, .029, .020, .015, .016}, "Das (2007)"},
    {"Michigan Beach", {.108, .044, .032, .022, .013, .011, .011}, "Das (2007)"},
    {"Tecate", {.168, .083, .058, .041, .029, .022, .022}, "Das (2007)"},
    {"US Silica #1", {.168, .088, .054, .032, .022, .016, .021}, "Das (2007)"},
    {"Niigata", {.082, .049, .024, .016, .015, .010, .008}, "Vardhanabhuti (2006)"},
    {"Ottawa", {.067, .037, .028, .015, .011, .008, .005}, "Vardhanabhuti (2006)"},
    {"Michigan Dune", {.140, .063, .046, .022, .018, .015, .012}, "Vardhanabhuti (2006)"},
}};

int run(const std::string& args, std::string& out, const TempDir& t) { return test::run_fourier_gen(args, out, t, 120); }

nlohmann::json packing_spectrum(const std::string& folder) {
  return nlohmann::json::parse(slurp(folder + "/packing.json"))["spectrum"];
}

TEST(Sands, EveryPresetLoadsWithItsSevenMeasuredModesAndSource) {
  const std::vector<SandPreset> sands = read_sand_presets(sand_presets_file());
  ASSERT_EQ(sands.size(), kPublished.size());
  for (std::size_t k = 0; k < sands.size(); ++k) {
    const SandPreset& s = sands[k];
    EXPECT_EQ(s.name, kPublished[k].name);
    for (int n = 2; n <= 8; ++n) EXPECT_EQ(s.d(n), kPublished[k].D[n - 2]) << s.name << " D" << n;
    EXPECT_EQ(s.decay_high, -2.0) << s.name;
    EXPECT_NE(s.citation.find(kPublished[k].who), std::string::npos) << s.citation;
    EXPECT_NE(s.citation.find("Mollon & Zhao, Granular Matter 14 (2012)"), std::string::npos) << s.citation;
    EXPECT_NE(s.source.find("beta2 = -2 (assumed; no published tail fitted)"), std::string::npos) << s.source;
    const Spectrum sp = sand_spectrum(s, 64, s.decay_high);
    for (int n = 2; n <= 8; ++n) EXPECT_EQ(sp.D[n], s.d(n));
    EXPECT_EQ(sp.D[16], s.d(8) * 0.5 * 0.5);
    EXPECT_NO_THROW(require_valid_for_random_phases(sp)) << s.name;
  }
}

TEST(Sands, FittedDecayIsTheLeastSquaresSlopeOfTheLogs) {
  SandPreset s;
  for (int n = 2; n <= 8; ++n) s.D[n - 2] = 0.09 * std::pow(n / 3.0, -1.7);
  EXPECT_NEAR(fitted_decay_low(s), -1.7, 1e-12);
  // Toyoura by hand: slope of ln D_n against ln(n/3), n = 3..7.
  const std::vector<SandPreset> sands = read_sand_presets(sand_presets_file());
  const SandPreset& toyoura = find_sand(sands, "Toyoura");
  double mx = 0, my = 0, sxy = 0, sxx = 0;
  for (int n = 3; n <= 7; ++n) mx += std::log(n / 3.0) / 5, my += std::log(toyoura.d(n)) / 5;
  for (int n = 3; n <= 7; ++n)
    sxy += (std::log(n / 3.0) - mx) * (std::log(toyoura.d(n)) - my), sxx += std::pow(std::log(n / 3.0) - mx, 2);
  EXPECT_NEAR(fitted_decay_low(toyoura), sxy / sxx, 1e-12);
  EXPECT_NEAR(fitted_decay_low(toyoura), -1.89, 0.005);
}

TEST(Sands, NamesIgnoreCaseSpacesAndPunctuationAndAnUnknownOneListsTheKnown) {
  const std::vector<SandPreset> sands = read_sand_presets(sand_presets_file());
  EXPECT_EQ(find_sand(sands, "us_silica_1").name, "US Silica #1");
  EXPECT_EQ(find_sand(sands, "MICHIGAN beach").name, "Michigan Beach");
  EXPECT_EQ(find_sand(sands, "michigan_dune").name, "Michigan Dune");
  TempDir t("sands_unknown");
  std::string out;
  EXPECT_NE(run("shape --sand granite --out " + (t / "g.csv"), out, t), 0);
  EXPECT_NE(out.find("unknown sand 'granite'"), std::string::npos) << out;
  for (const Published& p : kPublished) EXPECT_NE(out.find(p.name), std::string::npos) << p.name << ": " << out;
  EXPECT_FALSE(fs::exists(t / "g.csv"));
}

TEST(Sands, ListingPrintsTheNineSandsWithTheirNumbersAndSource) {
  TempDir t("sands_list");
  std::string out;
  ASSERT_EQ(run("sands", out, t), 0) << out;
  for (const Published& p : kPublished) {
    const auto line = out.find(std::string(p.name) + " ");
    ASSERT_NE(line, std::string::npos) << p.name;
    const std::string row = out.substr(line, out.find('\n', line) - line);
    EXPECT_NE(row.find(fmt::format("{:.3f}", p.D[0])), std::string::npos) << row;
    EXPECT_NE(row.find(p.who), std::string::npos) << row;
  }
  EXPECT_NE(out.find("source: D2..D8 measured; modes above 8 follow D8 (n/8)^beta2"), std::string::npos) << out;
  ASSERT_EQ(run("sands --json", out, t), 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  ASSERT_EQ(j.size(), 9u);
  EXPECT_EQ(j[7]["name"], "Ottawa");
  EXPECT_EQ(j[7]["D"]["8"], 0.005);
  EXPECT_NEAR(j[0]["decay_low_fitted"].get<double>(), -1.89, 0.005);
}

TEST(Sands, PackWithASandRunsAndD2ZeroKeepsTheOtherModes) {
  TempDir t("sands_pack");
  std::string out;
  ASSERT_EQ(run("pack --n 16 --sand toyoura --out " + (t / "toyoura"), out, t), 0) << out;
  const nlohmann::json plain = packing_spectrum(t / "toyoura");
  EXPECT_EQ(plain["source"], "sand");
  EXPECT_EQ(plain["sand"], "Toyoura");
  const auto& toyoura = kPublished[0].D;
  for (int n = 2; n <= 8; ++n) EXPECT_EQ(plain["D"][n], toyoura[n - 2]) << n;
  EXPECT_EQ(nlohmann::json::parse(slurp(t / "toyoura/packing.json"))["generator"]["n_points"], 512);

  // "Toyoura, not elongated".
  ASSERT_EQ(run("pack --n 16 --sand toyoura --d2 0 --out " + (t / "round"), out, t), 0) << out;
  const nlohmann::json round = packing_spectrum(t / "round");
  EXPECT_EQ(round["D"][2], 0.0);
  for (int n = 3; n <= 64; ++n) EXPECT_EQ(round["D"][n], plain["D"][n]) << n;
  EXPECT_EQ(round["overrides"], nlohmann::json({{"d2", 0.0}}));
}

TEST(Sands, OverridesSetTheirBandAndKeepItsMeasuredShape) {
  TempDir t("sands_override");
  std::string out;
  ASSERT_EQ(run("pack --n 16 --sand toyoura --d3 0.05 --d8 0.009 --decay-high -1 --out " + (t / "p"), out, t), 0)
      << out;
  const nlohmann::json s = packing_spectrum(t / "p");
  const auto& toyoura = kPublished[0].D;
  EXPECT_EQ(s["D"][2], toyoura[0]);
  for (int n = 3; n <= 7; ++n) EXPECT_NEAR(s["D"][n].get<double>(), toyoura[n - 2] * 0.5, 1e-15) << n;
  for (int n = 8; n <= 64; ++n) EXPECT_NEAR(s["D"][n].get<double>(), 0.009 * 8.0 / n, 1e-15) << n;
  EXPECT_NE(run("shape --sand toyoura --decay-low -1.5 --out " + (t / "g.csv"), out, t), 0);
  EXPECT_NE(out.find("--decay-low"), std::string::npos) << out;
}

TEST(Sands, ShapeWithASandHasItsSpectrum) {
  TempDir t("sands_shape");
  std::string out;
  ASSERT_EQ(run("shape --sand Daytona --seed 4 --r0 0.001 --out " + (t / "g.csv"), out, t), 0) << out;
  const Polygon p = read_contour_csv(t / "g.csv");
  ASSERT_EQ(p.size(), 512u);
  const ContourAnalysis a = analyze_contour(p, 512, 64);
  EXPECT_NEAR(a.shape.spectrum.D[2], 0.168, 0.01);
  EXPECT_NEAR(a.shape.spectrum.D[3], 0.079, 0.01);
  EXPECT_NEAR(a.shape.spectrum.D[8], 0.018, 0.01);
}

// An installed fourier_gen reads DATADIR/fourierdem/sands.json beside its BINDIR: a copy
// of the executable in PREFIX/bin lists the one sand of PREFIX/share/fourierdem/sands.json.
TEST(Sands, AnInstalledExecutableReadsThePrefixsFile) {
  TempDir t("sands_prefix");
  fs::create_directories(t.path / "bin");
  fs::create_directories(t.path / "share/fourierdem");
  fs::copy_file(FOURIER_GEN_EXE, t.path / "bin/fourier_gen");
  std::ofstream(t.path / "share/fourierdem/sands.json") << R"({"format": "fdem_sands", "format_version": 1,
    "sands": [{"name": "Test Sand", "D": {"2": 0.1, "3": 0.05, "4": 0.03, "5": 0.02, "6": 0.015, "7": 0.01, "8": 0.008},
               "decay_high": -2, "citation": "a test", "source": "made up"}]})";
  const std::string log = t / "log";
  ASSERT_EQ(std::system(((t / "bin/fourier_gen") + " sands > " + log + " 2>&1").c_str()), 0) << slurp(log);
  const std::string out = slurp(log);
  EXPECT_NE(out.find("Test Sand"), std::string::npos) << out;
  EXPECT_EQ(out.find("Toyoura"), std::string::npos) << out;
  EXPECT_NE(out.find(t / "share/fourierdem/sands.json"), std::string::npos) << out;
}

TEST(Sands, AMalformedPresetFileIsRefusedNamingTheSandAndEntry) {
  TempDir t("sands_bad");
  const auto error = [&](const std::string& sand) {
    std::ofstream(t / "s.json") << R"({"format": "fdem_sands", "format_version": 1, "sands": [)" + sand + "]}";
    return test::error_of([&] { read_sand_presets(t / "s.json"); });
  };
  const std::string good = R"("D": {"2": 0.1, "3": 0.05, "4": 0.03, "5": 0.02, "6": 0.015, "7": 0.01, "8": 0.008},
                              "decay_high": -2, "citation": "c", "source": "s")";
  EXPECT_EQ(error(R"({"name": "A", )" + good + "}"), "");
  EXPECT_NE(error(R"({"name": "A", "D": {"2": -0.1}, "citation": "c", "source": "s"})").find("sand 'A': \"D\" must give the modes 2..8"),
            std::string::npos);
  std::string negative = good;
  negative.replace(negative.find("0.05"), 4, "-0.05");
  EXPECT_NE(error(R"({"name": "A", )" + negative + "}").find("sand 'A': D3 = -0.05 must be"), std::string::npos);
  EXPECT_NE(error(R"({"name": "A", )" + good + R"(}, {"name": "a", )" + good + "}").find("same name"), std::string::npos);
  std::ofstream(t / "other.json") << R"({"format": 7, "sands": []})";
  EXPECT_NE(test::error_of([&] { read_sand_presets(t / "other.json"); }).find("other.json: not an fdem_sands file"),
            std::string::npos);
}

}  // namespace
}  // namespace fdem
