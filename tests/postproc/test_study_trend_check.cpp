// The trend test behind every claim: the slope over every seed against the claimed
// direction, and how the verdicts of a claim's parts combine.
#include "postproc/study/trend_check.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fdem::study;

namespace {

// Three seeds per D3 around value = base + slope·D3, scattered by ±noise.
std::vector<TrendPoint> seeded_line(double slope, double noise) {
  std::vector<TrendPoint> pts;
  for (double d3 : {0.0, 0.06, 0.12, 0.18})
    for (double u : {-1.0, 0.0, 1.0}) pts.push_back({d3, 0.5 + slope * d3 + noise * u});
  return pts;
}

}  // namespace

TEST(StudyTrendCheck, ASlopeResolvedWithTheClaimedSignHolds) {
  const auto t = check_slope(seeded_line(1.0, 0.01), +1);
  EXPECT_EQ(t.verdict, Verdict::holds) << t.detail;
  EXPECT_NEAR(t.slope, 1.0, 1e-9);
  EXPECT_EQ(t.n, 12);
  EXPECT_EQ(t.dof, 10);
  EXPECT_LT(t.low, 1.0);
  EXPECT_GT(t.high, 1.0);
  EXPECT_NE(t.detail.find("claimed > 0"), std::string::npos) << t.detail;
}

TEST(StudyTrendCheck, ASlopeResolvedWithTheOtherSignDoesNotHold) {
  EXPECT_EQ(check_slope(seeded_line(1.0, 0.01), -1).verdict, Verdict::does_not_hold);
  EXPECT_EQ(check_slope(seeded_line(-1.0, 0.01), -1).verdict, Verdict::holds);
}

TEST(StudyTrendCheck, ASlopeWithinTheScatterIsNotResolved) {
  EXPECT_EQ(check_slope(seeded_line(0.1, 0.2), +1).verdict, Verdict::not_resolved);
}

TEST(StudyTrendCheck, TooFewCasesOrOneD3IsNotTested) {
  EXPECT_EQ(check_slope({{0, 1.0}, {0.1, 1.1}}, +1).verdict, Verdict::not_tested);
  EXPECT_EQ(check_slope({{0.1, 1.0}, {0.1, 1.1}, {0.1, 1.2}}, +1).verdict, Verdict::not_tested);
  EXPECT_EQ(check_slope({{0, 1.0}, {0.1, NAN}, {0.2, NAN}}, +1).verdict, Verdict::not_tested);
}

TEST(StudyTrendCheck, Combine) {
  EXPECT_EQ(combine({Verdict::holds, Verdict::holds}), Verdict::holds);
  EXPECT_EQ(combine({Verdict::holds, Verdict::not_tested}), Verdict::not_tested);
  EXPECT_EQ(combine({Verdict::not_tested, Verdict::does_not_hold}), Verdict::does_not_hold);
  EXPECT_EQ(combine({Verdict::holds, Verdict::not_resolved}), Verdict::not_resolved);
  EXPECT_EQ(combine({}), Verdict::not_tested);
}
