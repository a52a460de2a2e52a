// The paper's case list of the runner's options (paper_case_list.h): the single-seed
// study with its scatter and rate cases, the ensemble seed-major, the same lines as
// input_scripts/studies/paper.json, and a D3 that is no number refused.
#include "postproc/study/paper_case_list.h"

#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

using namespace fdem::study;

namespace {

std::vector<std::string> lines(const StudySpec& spec) {
  std::vector<std::string> out;
  for (const CaseLine& c : expand_cases(spec)) out.push_back(format_case_line(c));
  return out;
}

}  // namespace

TEST(StudyPaperCaseList, OneSeedHasTheSeriesTheSecondSeedAndTheSlowerCase) {
  PaperListOptions opt;
  opt.d3 = {"0", "0.12"};
  EXPECT_EQ(lines(paper_study_spec(opt)),
            (std::vector<std::string>{"d3_0.00 0 1 main - 1 - -", "d3_0.12 0.12 1 main - 1 - -",
                                      "d3_0.12_seed2 0.12 2 scatter d3_0.12 1 - -",
                                      "d3_0.12_slow4 0.12 1 rate d3_0.12 0.25 - -"}));
  opt.scatter_d3.reset();
  opt.rate_d3 = "0";
  opt.seed = 3;
  EXPECT_EQ(lines(paper_study_spec(opt)),
            (std::vector<std::string>{"d3_0.00 0 3 main - 1 - -", "d3_0.12 0.12 3 main - 1 - -",
                                      "d3_0.00_slow4 0 3 rate d3_0.00 0.25 - -"}));
}

TEST(StudyPaperCaseList, AnEnsembleIsSeedMajorThenTheSlowerCasesAndHasNoScatterCase) {
  PaperListOptions opt;
  opt.d3 = {"0", "0.12"};
  opt.seeds = 2;
  opt.seed = 3;
  EXPECT_EQ(lines(paper_study_spec(opt)),
            (std::vector<std::string>{"d3_0.00_s3 0 3 main - 1 - -", "d3_0.12_s3 0.12 3 main - 1 - -",
                                      "d3_0.00_s4 0 4 main - 1 - -", "d3_0.12_s4 0.12 4 main - 1 - -",
                                      "d3_0.12_slow4_s3 0.12 3 rate d3_0.12_s3 0.25 - -",
                                      "d3_0.12_slow4_s4 0.12 4 rate d3_0.12_s4 0.25 - -"}));
}

TEST(StudyPaperCaseList, FourSeedsAreThePapersCaseList) {
  PaperListOptions opt;
  opt.seeds = 4;
  const auto from_options = lines(paper_study_spec(opt));
  EXPECT_EQ(from_options.size(), 24u);
  EXPECT_EQ(from_options, lines(read_study_spec(std::string(FDEM_SOURCE_DIR) + "/input_scripts/studies/paper.json")));
}

TEST(StudyPaperCaseList, ADThreeThatIsNoNumberIsRefusedNamingTheOption) {
  for (const auto& [d3, scatter, rate, message] :
       std::vector<std::tuple<std::string, std::string, std::string, std::string>>{
           {"x", "0.12", "0.12", "--d3 must be a number >= 0, not 'x'"},
           {"0.1", "0.1.2", "0.12", "--scatter-d3 must be a number >= 0, not '0.1.2'"},
           {"0.1", "0.12", "-1", "--rate-d3 must be a number >= 0, not '-1'"}}) {
    PaperListOptions opt;
    opt.d3 = {d3};
    opt.scatter_d3 = scatter;
    opt.rate_d3 = rate;
    try {
      paper_study_spec(opt);
      ADD_FAILURE() << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
}
