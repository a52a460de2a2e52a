// The report of a case-list study (postproc/study/group_report.h) on synthetic cases with
// known differences: its groups, intervals and verdicts.
#include "postproc/study/group_report.h"

#include "test_study_synthetic.h"

#include <gtest/gtest.h>

using namespace fdem::study;
using synthetic::Law;

namespace {

StudySpec two_entries(int seeds) {
  StudySpec s;
  s.study = "shapes";
  s.grains = 100;
  s.seeds = seeds;
  s.target_strain = "0.3";
  CaseTemplate round{"round", "0", {}, {}, "main", "", "1", {}};
  CaseTemplate angular{"angular_grains", "0.18", {"--d2", "0.1"}, {{"pressure", "3000000"}}, "main", "", "1", {}};
  s.cases = {round, angular};
  return s;
}

std::vector<StudyCase> cases_of(const Law& law, int seeds) {
  std::vector<StudyCase> c;
  for (int k = 1; k <= seeds; ++k) {
    c.push_back(synthetic::make_case(law, fmt::format("round_s{}", k), 0.0, k));
    c.push_back(synthetic::make_case(law, fmt::format("angular_grains_s{}", k), 0.18, k));
  }
  return c;
}

TEST(GroupReport, GroupsAreTheEntriesSeedsAndOnlyTheirFinishedCases) {
  Law law;
  law.random_noise = true;
  auto cases = cases_of(law, 4);
  cases.push_back(synthetic::make_case(law, "round_s5", 0.0, 5));      // a seed the list does not have
  cases.push_back(synthetic::make_case(law, "roundabout_s1", 0.0, 1)); // another entry's name
  cases[0].done = false;                                                // round_s1 unfinished
  const auto groups = group_by_entry(cases, two_entries(4));
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].id, "round");
  EXPECT_EQ(groups[0].seeds(), (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(groups[1].seeds(), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(groups[1].title, "angular-grains");  // no gnuplot subscript
}

TEST(GroupReport, ADifferenceTheSeedsResolveIsStatedWithItsIntervalAndSide) {
  Law law;
  law.random_noise = true;
  const auto cases = cases_of(law, 4);
  const auto spec = two_entries(4);
  const auto md = group_report_markdown(spec, group_by_entry(cases, spec), {}, "summary.csv");
  EXPECT_NE(md.find("| angular_grains | 0.18 | `--d2 0.1` | `pressure=3000000` | 1, 2, 3, 4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| angular_grains | 4 | 0.6"), std::string::npos) << md;  // peak q/p 0.45 + 0.18, ± its half-width
  EXPECT_NE(md.find(" ± "), std::string::npos);
  // Peak q/p: 0.45 + 1.0·D3 in the synthetic law, 1 % seed noise: 0.18 higher, resolved.
  const auto row = md.find("| peak q/p | 0.1", md.find("**angular_grains** against round"));
  ASSERT_NE(row, std::string::npos) << md;
  EXPECT_NE(md.substr(row, md.find('\n', row) - row).find("| higher |"), std::string::npos) << md;
  // Without the trend the difference is the noise: not resolved.
  law.peak_slope = 0;
  const auto flat = cases_of(law, 4);
  const auto md_flat = group_report_markdown(spec, group_by_entry(flat, spec), {}, "summary.csv");
  const auto r = md_flat.find("| peak q/p |", md_flat.find("**angular_grains** against round"));
  EXPECT_NE(md_flat.substr(r, md_flat.find('\n', r) - r).find("| not resolved |"), std::string::npos) << md_flat;
}

TEST(GroupReport, AQuantityTheLoadingHoldsIsTheSameNotADifference) {
  // Undrained shears: ε_v is 0 to round-off in every seed; its Welch interval has width 0
  // and would call 1e-16 a difference.
  Law law;
  law.random_noise = true;
  auto cases = cases_of(law, 3);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    cases[k].metrics.max_contraction = k % 2 ? 2.220446049250313e-16 : 1.1102230246251565e-16;
    cases[k].metrics.final_eps_v = 0.0;
  }
  const auto spec = two_entries(3);
  const auto md = group_report_markdown(spec, group_by_entry(cases, spec), {}, "summary.csv");
  EXPECT_NE(md.find("| max contraction | 0 | – | the same in every seed |"), std::string::npos) << md;
  EXPECT_NE(md.find("| final ε_v | 0 | – | the same in every seed |"), std::string::npos) << md;
  const auto row = md.find("| peak q/p |", md.find("**angular_grains** against round"));
  EXPECT_NE(md.substr(row, md.find('\n', row) - row).find("| higher |"), std::string::npos) << md;
}

TEST(GroupReport, TheListsOwnPairsAreCompared) {
  Law law;
  law.random_noise = true;
  const auto cases = cases_of(law, 4);
  auto spec = two_entries(4);
  spec.compare = {{"round", "angular_grains"}};
  const auto md = group_report_markdown(spec, group_by_entry(cases, spec), {}, "summary.csv");
  EXPECT_NE(md.find("## Findings: the compared cases"), std::string::npos) << md;
  EXPECT_NE(md.find("**round** against angular_grains:"), std::string::npos) << md;
  EXPECT_EQ(md.find("**angular_grains** against round"), std::string::npos) << md;
  const auto row = md.find("| peak q/p | -0.1", md.find("**round** against"));
  ASSERT_NE(row, std::string::npos) << md;
  EXPECT_NE(md.substr(row, md.find('\n', row) - row).find("| lower |"), std::string::npos) << md;
}

TEST(GroupReport, OneSeedGivesMeansWithoutIntervals) {
  const auto cases = cases_of(Law{}, 1);
  const auto spec = two_entries(1);
  const auto md = group_report_markdown(spec, group_by_entry(cases, spec), {}, "summary.csv");
  EXPECT_NE(md.find("| round | 1 | 0.45 |"), std::string::npos) << md;  // the value alone
  EXPECT_NE(md.find("| peak q/p | 0.18", md.find("against round")), std::string::npos) << md;
  EXPECT_NE(md.find("| n/a |"), std::string::npos);
}

}  // namespace
