// Per-case metrics read off the first row and the σxx column: the consolidated sample's
// bond order and how often the servo left the lateral stress.
#include "postproc/study/case_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fdem::study;

namespace {

CsvColumns curve(bool with_psi6) {
  CsvColumns t;
  t.path = "hand-made";
  t.names = {"eps_a", "q_over_p", "sxx"};
  t.values = {{0, 0.01, 0.02, 0.03}, {0, 0.3, 0.4, 0.35}, {1e6, 1.06e6, 0.94e6, 1.01e6}};
  if (with_psi6) {
    t.names.insert(t.names.end(), {"psi6_local", "psi6_global"});
    t.values.push_back({0.71, 0.6, 0.5, 0.5});
    t.values.push_back({0.32, 0.2, 0.1, 0.1});
  }
  return t;
}

}  // namespace

TEST(CaseMetrics, BondOrderIsThatOfTheConsolidatedSample) {
  const CaseMetrics m = compute_case_metrics(curve(true), NAN);
  EXPECT_DOUBLE_EQ(m.psi6_local_initial, 0.71);
  EXPECT_DOUBLE_EQ(m.psi6_global_initial, 0.32);
  const CaseMetrics old = compute_case_metrics(curve(false), NAN);  // a run before the columns
  EXPECT_TRUE(std::isnan(old.psi6_local_initial));
  EXPECT_TRUE(std::isnan(old.psi6_global_initial));
}

TEST(CaseMetrics, LateralStressOffTargetCountsRowsOutsideTheBand) {
  MetricOptions opt;
  EXPECT_DOUBLE_EQ(compute_case_metrics(curve(true), NAN, opt).lateral_off_target, 0.5);  // 1.06, 0.94 MPa
  opt.lateral_tolerance = 0.07;
  EXPECT_DOUBLE_EQ(compute_case_metrics(curve(true), NAN, opt).lateral_off_target, 0.0);
  opt.lateral_stress = 2e6;
  EXPECT_DOUBLE_EQ(compute_case_metrics(curve(true), NAN, opt).lateral_off_target, 1.0);
}
