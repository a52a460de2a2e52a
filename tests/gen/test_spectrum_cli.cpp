// The spectrum options of shape and pack (fourier_gen/cli_spectrum_options.h): --d8 and
// its older name --tail, the decays, the default contour point count, and the errors
// that name the value.
#include "fourier_gen/grain_files.h"
#include "packing_fixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

namespace fdem {
namespace {

using test::slurp;
using test::TempDir;

int run(const std::string& args, std::string& out, const TempDir& t) { return test::run_fourier_gen(args, out, t, 120); }

TEST(SpectrumCli, D8AndTailAreOneValue) {
  TempDir t("spec_d8");
  std::string out;
  ASSERT_EQ(run("shape --d3 0.1 --d8 0.01 --seed 2 --out " + (t / "d8.csv"), out, t), 0) << out;
  ASSERT_EQ(run("shape --d3 0.1 --tail 0.01 --seed 2 --out " + (t / "tail.csv"), out, t), 0) << out;
  ASSERT_EQ(run("shape --d3 0.1 --d8 0.01 --tail 0.01 --seed 2 --out " + (t / "both.csv"), out, t), 0) << out;
  EXPECT_EQ(slurp(t / "d8.csv"), slurp(t / "tail.csv"));
  EXPECT_EQ(slurp(t / "d8.csv"), slurp(t / "both.csv"));
  EXPECT_NE(run("shape --d3 0.1 --d8 0.01 --tail 0.02 --out " + (t / "x.csv"), out, t), 0);
  EXPECT_NE(out.find("--d8 0.01 and --tail 0.02 disagree"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(t / "x.csv"));
}

TEST(SpectrumCli, DecaysReachThePackingsSpectrum) {
  TempDir t("spec_decay");
  std::string out;
  ASSERT_EQ(run("pack --n 16 --d3 0.1 --decay-low -1.6 --d8 0.01 --decay-high -1 --nmax 32 --out " + (t / "p"), out, t), 0)
      << out;
  const nlohmann::json j = nlohmann::json::parse(slurp(t / "p/packing.json"));
  const nlohmann::json& s = j["spectrum"];
  EXPECT_EQ(s["source"], "law");
  EXPECT_EQ(s["decay_low"], -1.6);
  EXPECT_EQ(s["decay_high"], -1.0);
  EXPECT_EQ(s["tail"], 0.01);
  ASSERT_EQ(s["D"].size(), 33u);
  for (int n = 3; n <= 7; ++n) EXPECT_NEAR(s["D"][n].get<double>(), 0.1 * std::pow(n / 3.0, -1.6), 1e-16) << n;
  for (int n = 8; n <= 32; ++n) EXPECT_NEAR(s["D"][n].get<double>(), 0.01 * 8.0 / n, 1e-16) << n;
  EXPECT_EQ(j["generator"]["n_points"], 256);
}

TEST(SpectrumCli, TheDefaultPointCountFollowsTheHighestMode) {
  TempDir t("spec_points");
  std::string out;
  const auto points = [&](const std::string& spectrum) {
    EXPECT_EQ(run("shape " + spectrum + " --out " + (t / "g.csv"), out, t), 0) << out;
    return read_contour_csv(t / "g.csv").size();
  };
  EXPECT_EQ(points("--d3 0.12"), 128u);  // the study's: no mode above 7
  EXPECT_EQ(points("--d3 0.12 --d8 0.01"), 512u);
  EXPECT_EQ(points("--d3 0.12 --d8 0.01 --nmax 24"), 192u);
  EXPECT_EQ(points("--d3 0.12 --d8 0.01 --points 129"), 129u);
  EXPECT_NE(run("shape --d3 0.12 --d8 0.01 --points 128 --out " + (t / "x.csv"), out, t), 0);
  EXPECT_NE(out.find("--points 128 is too few contour points for the spectrum's highest mode n = 64"), std::string::npos)
      << out;
}

TEST(SpectrumCli, BadValuesAreRefusedNamingThem) {
  TempDir t("spec_bad");
  std::string out;
  const auto refused = [&](const std::string& args, const std::string& said) {
    EXPECT_NE(run(args + " --out " + (t / "x"), out, t), 0) << args;
    EXPECT_NE(out.find(said), std::string::npos) << args << ": " << out;
  };
  refused("shape --d3 0.1 --d2 -0.1", "-0.1 must be >= 0");
  refused("shape --d3 -0.05", "-0.05 must be >= 0");
  refused("shape --d3 0.1 --decay-high nan", "nan is not a finite number");
  refused("shape --d3 0.1 --decay-low inf", "inf is not a finite number");
  refused("shape --d2 0.1", "--d2 requires --d3 or --sand");
  refused("shape --decay-high -1", "--decay-high requires --d3 or --sand");
  refused("shape --d3 0.3 --d2 0.6",
          "spectrum refused: D2 0.6 + D3 0.3 + D4 0.1687 + D5 0.108 + D6 0.075 + D7 0.0551 = 1.3069");
  refused("pack --n 16 --d3 0.3 --d2 0.6", "spectrum refused: D2 0.6 + D3 0.3");
  EXPECT_FALSE(std::filesystem::exists(t / "x"));
}

}  // namespace
}  // namespace fdem
