// Whether a packing regenerated from its seed is the committed one (packing_identity.h,
// fdem_case same-packing): what counts as the same, and what the message names.
#include "postproc/study/packing_identity.h"

#include "temp_dir.h"  // tests/core

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using fdem::study::packing_difference;
using fdem::study::packing_file_difference;
using nlohmann::json;

namespace {

const json kCommitted = json::parse(R"({"Lx": 0.6029199041249499, "n_grains": 2000, "seed": 3,
  "generator": {"lloyd_iterations": 50, "radius_min": 0.006},
  "spectrum": {"D": [1.0, 0.0, 0.0, 0.12]}})");

}  // namespace

TEST(PackingIdentity, TheSamePackingAndOneWithMoreEntriesAreTheSame) {
  EXPECT_EQ(packing_difference(kCommitted, kCommitted), std::nullopt);
  json more = kCommitted;
  more["shape_loss_max"] = 0.14;            // a statistic a newer generator records
  more["generator"]["n_angles"] = 48;
  more["n_grains"] = 2000.0;                // the same number, written as a double
  EXPECT_EQ(packing_difference(kCommitted, more), std::nullopt);
}

TEST(PackingIdentity, AChangedOrMissingEntryIsNamedWithBothValues) {
  json box = kCommitted;
  box["Lx"] = 0.6029199041249500;
  EXPECT_EQ(packing_difference(kCommitted, box).value_or(""),
            "Lx: committed 0.6029199041249499, regenerated 0.60291990412495");
  json nested = kCommitted;
  nested["generator"].erase("lloyd_iterations");
  EXPECT_EQ(packing_difference(kCommitted, nested).value_or(""),
            "generator.lloyd_iterations: committed 50, regenerated missing");
  json spectrum = kCommitted;
  spectrum["spectrum"]["D"][3] = 0.18;     // arrays compare whole
  EXPECT_EQ(packing_difference(kCommitted, spectrum).value_or(""),
            "spectrum.D: committed [1.0,0.0,0.0,0.12], regenerated [1.0,0.0,0.0,0.18]");
  json type = kCommitted;
  type["generator"] = 7;
  EXPECT_NE(packing_difference(kCommitted, type), std::nullopt);
}

TEST(PackingIdentity, FilesThatCannotBeReadAreNamed) {
  const fdem::test::TempDir tmp("packid");
  const fs::path dir = tmp.path;
  const fs::path good = dir / "packing.json", bad = dir / "bad.json";
  std::ofstream(good) << kCommitted.dump(2);
  std::ofstream(bad) << "{\"Lx\": 0.6,";
  EXPECT_EQ(packing_file_difference(good.string(), good.string()), std::nullopt);
  try {
    (void)packing_file_difference(good.string(), bad.string());
    ADD_FAILURE() << "a truncated file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  try {
    (void)packing_file_difference((dir / "none.json").string(), good.string());
    ADD_FAILURE() << "a missing file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("none.json"), std::string::npos) << e.what();
  }
}
