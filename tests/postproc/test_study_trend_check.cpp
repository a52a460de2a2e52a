// The trend test behind every claim: direction, reversals and the scatter threshold.
#include "postproc/study/trend_check.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fdem::study;

TEST(StudyTrendCheck, MonotonicIncreaseHolds) {
  const auto t = check_trend({{0.12, 0.7}, {0, 0.5}, {0.06, 0.6}}, +1, 0.05);
  EXPECT_EQ(t.verdict, Verdict::holds);
  EXPECT_NEAR(t.change, 0.2, 1e-12);   // sorted by D3 before comparing
  EXPECT_NEAR(t.worst_step, 0.1, 1e-12);
}

TEST(StudyTrendCheck, DifferenceWithinScatterDoesNotHold) {
  const auto t = check_trend({{0, 0.50}, {0.18, 0.53}}, +1, 0.05);
  EXPECT_EQ(t.verdict, Verdict::does_not_hold);
}

TEST(StudyTrendCheck, SignificantReversalDoesNotHold) {
  // Overall rise 0.3 but a drop of 0.2 between 0.06 and 0.12, larger than the scatter.
  const auto t = check_trend({{0, 0.5}, {0.06, 0.9}, {0.12, 0.7}, {0.18, 0.8}}, +1, 0.05);
  EXPECT_EQ(t.verdict, Verdict::does_not_hold);
  EXPECT_NEAR(t.worst_step, -0.2, 1e-12);
  // The same wiggle inside the scatter is tolerated.
  EXPECT_EQ(check_trend({{0, 0.5}, {0.06, 0.72}, {0.12, 0.7}, {0.18, 0.8}}, +1, 0.05).verdict,
            Verdict::holds);
}

TEST(StudyTrendCheck, DecreasingDirection) {
  EXPECT_EQ(check_trend({{0, 1.0}, {0.1, 0.5}}, -1, 0.1).verdict, Verdict::holds);
  EXPECT_EQ(check_trend({{0, 0.5}, {0.1, 1.0}}, -1, 0.1).verdict, Verdict::does_not_hold);
}

TEST(StudyTrendCheck, TooFewCasesIsNotTested) {
  EXPECT_EQ(check_trend({{0, 1.0}}, +1, 0.1).verdict, Verdict::not_tested);
  EXPECT_EQ(check_trend({{0, 1.0}, {0.1, NAN}}, +1, 0.1).verdict, Verdict::not_tested);
}

TEST(StudyTrendCheck, UnmeasuredScatterCountsAsZeroAndIsSaid) {
  const auto t = check_trend({{0, 0.50}, {0.18, 0.51}}, +1, NAN);
  EXPECT_EQ(t.verdict, Verdict::holds);
  EXPECT_NE(t.detail.find("not measured"), std::string::npos);
}

TEST(StudyTrendCheck, ExceedsAndCombine) {
  EXPECT_EQ(check_exceeds(2.0, 1.0, 0.5), Verdict::holds);
  EXPECT_EQ(check_exceeds(2.0, 1.8, 0.5), Verdict::does_not_hold);
  EXPECT_EQ(check_exceeds(NAN, 1.0, 0.5), Verdict::not_tested);
  EXPECT_EQ(combine({Verdict::holds, Verdict::holds}), Verdict::holds);
  EXPECT_EQ(combine({Verdict::holds, Verdict::not_tested}), Verdict::not_tested);
  EXPECT_EQ(combine({Verdict::not_tested, Verdict::does_not_hold}), Verdict::does_not_hold);
  EXPECT_EQ(combine({}), Verdict::not_tested);
}
