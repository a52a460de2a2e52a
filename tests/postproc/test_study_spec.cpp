// Case lists (postproc/study/study_spec.h): what they expand to, and what they refuse.
#include "postproc/study/study_spec.h"

#include "temp_dir.h"  // tests/core

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace fdem::study;

namespace {

struct StudySpecTest : ::testing::Test {
  fdem::test::TempDir dir{"study_spec"};
  std::string file = dir / "list.json";
  StudySpec read(const std::string& text) {
    std::ofstream(file) << text;
    return read_study_spec(file);
  }
  // The message read_study_spec() refuses `text` with, "" if it takes it.
  std::string refusal(const std::string& text) {
    try {
      read(text);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
};

const char* kHead = R"("study": "s", "grains": 100, "target_strain": 0.3, )";

std::vector<std::string> lines(const StudySpec& s) {
  std::vector<std::string> v;
  for (const CaseLine& c : expand_cases(s)) v.push_back(format_case_line(c));
  return v;
}

TEST_F(StudySpecTest, AnEnsembleRunsEveryCaseSeedMajorThenTheCasesThatRepeatOthers) {
  const auto s = read(std::string("{") + kHead + R"("seed": 3, "seeds": 2, "cases": [
      {"name": "toyoura", "d3": 0.1, "pack": ["--sand", "toyoura"]},
      {"name": "toyoura_slow", "d3": 0.1, "pack": ["--sand", "toyoura"], "reference": "toyoura", "rate_factor": 0.5},
      {"name": "dense", "d3": 0, "vars": {"pressure": 3e6, "mu_shear": "0.3"}}]})");
  const std::vector<std::string> want = {
      "toyoura_s3 0.1 3 main - 1 --sand,toyoura -", "dense_s3 0 3 main - 1 - mu_shear=0.3,pressure=3000000",
      "toyoura_s4 0.1 4 main - 1 --sand,toyoura -", "dense_s4 0 4 main - 1 - mu_shear=0.3,pressure=3000000",
      "toyoura_slow_s3 0.1 3 rate toyoura_s3 0.5 --sand,toyoura -",
      "toyoura_slow_s4 0.1 4 rate toyoura_s4 0.5 --sand,toyoura -"};
  EXPECT_EQ(lines(s), want);
  EXPECT_EQ(format_study_settings(s), "STUDY_NAME=s\nN_GRAINS=100\nSEED=3\nSEEDS=2\nTARGET=0.3\n");
}

TEST_F(StudySpecTest, ASingleSeedStudyRunsEveryCaseOnceWithItsOwnSeed) {
  const auto s = read(std::string("{") + kHead + R"("cases": [
      {"name": "a", "d3": 0.12}, {"name": "a_seed2", "d3": 0.12, "seed": 2, "reference": "a"}]})");
  EXPECT_EQ(lines(s), (std::vector<std::string>{"a 0.12 1 main - 1 - -", "a_seed2 0.12 2 scatter a 1 - -"}));
  EXPECT_EQ(format_study_settings(s).find("SEEDS=\n") != std::string::npos, true);
}

TEST_F(StudySpecTest, WhatTheRunnerCannotRunIsRefusedNamingTheEntryKeyAndValue) {
  const std::string h = std::string("{") + kHead;
  const std::vector<std::pair<std::string, std::string>> bad = {
      {h + R"("cases": [{"name": "a", "d3": 0.1, "colour": 1}]})", "cases[0]: unknown key \"colour\""},
      {h + R"("cases": [{"name": "a"}]})", "cases[0] \"a\": d3 missing: needs a number >= 0"},
      {h + R"("cases": [{"name": "a", "d3": -0.1}]})", "d3 -0.1: needs a number >= 0"},
      {h + R"("cases": [{"name": "a b", "d3": 0}]})", "name 'a b': letters, digits"},
      {h + R"("cases": [{"name": "a", "d3": 0}, {"name": "a", "d3": 1}]})", "cases[1]: name 'a' given twice"},
      {h + R"("cases": [{"name": "a", "d3": 0, "reference": "z", "rate_factor": 0.5}]})", "reference 'z' is no case"},
      {h + R"("cases": [{"name": "a", "d3": 0}, {"name": "b", "d3": 0.1, "reference": "a", "rate_factor": 0.5}]})",
       "d3 and pack must be those of its reference 'a'"},
      {h + R"("cases": [{"name": "a", "d3": 0, "rate_factor": 0.5}]})", "rate_factor 0.5: only a rate case"},
      {h + R"("cases": [{"name": "a", "d3": 0, "pack": ["--out", "x"]}]})", "pack option --out: set by the runner"},
      {h + R"("cases": [{"name": "a", "d3": 0, "pack": ["--sand", "Michigan Dune"]}]})",
       "pack option 'Michigan Dune': must be one word"},
      {h + R"("cases": [{"name": "a", "d3": 0, "vars": {"strain_rate": 2}}]})", "vars strain_rate: set by the runner"},
      {h + R"("cases": [{"name": "a", "d3": 0, "vars": {"loading": "a,b"}}]})", "vars loading 'a,b': must be one word"},
      {h + R"("seeds": 2, "cases": [{"name": "a", "d3": 0, "seed": 4}]})", "a \"seed\" of its own in an ensemble"},
      {h + R"("cases": []})", "needs \"cases\", a non-empty list"},
      {R"({"study": "s", "grains": 0, "target_strain": 0.3, "cases": [{"name": "a", "d3": 0}]})",
       "grains 0: must be a whole number >= 1"},
      {R"({"study": "s", "grains": 10, "target_strain": -1, "cases": [{"name": "a", "d3": 0}]})",
       "target_strain -1: must be a positive number"},
      {h + R"("cases": [{"name": "a", "d3": 0}], "compare": [["a", "b"]]})", "compare[0]: 'b' is no case of the list"},
      {h + R"("cases": [{"name": "a", "d3": 0}], "compare": [["a"]]})", "compare[0] [\"a\"]: must be a pair"},
      {R"({"study": "s", "grains": 10, )", "not JSON"}};
  for (const auto& [text, expected] : bad) {
    const std::string why = refusal(text);
    EXPECT_NE(why.find(expected), std::string::npos) << text << "\n -> '" << why << "'";
    EXPECT_EQ(why.rfind(file, 0), 0u) << why;  // names the file first
  }
}

TEST_F(StudySpecTest, TheCommittedCaseListsAreValid) {
  int lists = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::string(FDEM_SOURCE_DIR) + "/input_scripts/studies")) {
    if (f.path().extension() != ".json") continue;
    ++lists;
    EXPECT_NO_THROW(read_study_spec(f.path().string())) << f.path();
  }
  EXPECT_GE(lists, 4);
  EXPECT_EQ(expand_cases(read_study_spec(std::string(FDEM_SOURCE_DIR) + "/input_scripts/studies/paper.json")).size(),
            24u);
}

}  // namespace
