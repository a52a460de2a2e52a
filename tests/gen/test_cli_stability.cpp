// Shapes the generator must refuse before any DEM run: a spectrum whose r(θ) reaches 0
// (no star-shaped grain exists), and too few ODEC circles to keep a grain's shape
// (fourier_gen pack --max-shape-loss). Each refusal names the value and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "packing_fixture.h"

namespace {

using fdem::test::run_fourier_gen;
using fdem::test::slurp;
using fdem::test::TempDir;
namespace fs = std::filesystem;

TEST(GeneratorStability, SpectrumWithNonPositiveRadiusIsRefusedNamingTheMode) {
  TempDir t("stab_spectrum");
  std::string out;
  // D_3 = 1.2 alone gives r(θ)/r0 = 1 + 1.2 cos(3θ + φ), negative over a third of the turn:
  // refused before any grain is drawn (the modes sum to >= 1), naming the mode.
  std::ofstream(t / "bad.txt") << "3 1.2\n";
  EXPECT_NE(run_fourier_gen("shape --spectrum " + (t / "bad.txt") + " --out " + (t / "g.csv"), out, t), 0);
  EXPECT_NE(out.find("spectrum refused: D3 1.2 = 1.2000"), std::string::npos) << out;
  EXPECT_NE(out.find("r(theta)/r0 = 1 - 1.2000 = -0.2000"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "g.csv"));
  EXPECT_NE(run_fourier_gen("pack --n 20 --spectrum " + (t / "bad.txt") + " --out " + (t / "p"), out, t), 0);
  EXPECT_NE(out.find("spectrum refused: D3 1.2"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "p"));
}

TEST(GeneratorStability, TooFewCirclesToKeepTheShapeAreRefused) {
  TempDir t("stab_circles");
  std::string out;
  // d_min = 0.3 r0: a band of 0.3 r0 is "covered", so a few large circles remain, far
  // (Hausdorff) from a D3 = 0.02 contour that departs only a few percent from a disc.
  EXPECT_NE(run_fourier_gen("pack --n 30 --d3 0.02 --seed 1 --d-min 0.3 --out " + (t / "coarse"), out, t), 0);
  EXPECT_NE(out.find("keeps too little of its shape"), std::string::npos) << out;
  EXPECT_NE(out.find("--max-shape-loss 1.00"), std::string::npos) << out;
  EXPECT_NE(out.find("lower --d-min (now 0.3)"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "coarse"));
  // The defaults keep the shape; the packing records its largest loss, below the limit.
  ASSERT_EQ(run_fourier_gen("pack --n 30 --d3 0.02 --seed 1 --out " + (t / "fine"), out, t), 0) << out;
  const auto meta = nlohmann::json::parse(slurp(t / "fine/packing.json"));
  const double loss = meta["stats"]["shape_loss_max"];
  EXPECT_GT(loss, 0.0);
  EXPECT_LT(loss, 1.0);
  // Discs have nothing to lose: one circle each, loss 0, whatever d_min.
  ASSERT_EQ(run_fourier_gen("pack --n 30 --d3 0 --seed 1 --d-min 0.3 --out " + (t / "discs"), out, t), 0) << out;
  EXPECT_EQ(nlohmann::json::parse(slurp(t / "discs/packing.json"))["stats"]["shape_loss_max"], 0.0);
}

}  // namespace
