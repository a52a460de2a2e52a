// Critical state detection and the state numbers (postproc/study/critical_state.h) on curves with
// known slopes.
#include "postproc/study/critical_state.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

struct Curve {
  std::vector<double> eps_a, eps_v, qp, p;
};

// ε_v = a ε_a + b ε_a² (dilatancy a + 2bε), q/p = r0 + r1 ε_a, p constant, 401 rows to 0.4.
Curve curve(double a, double b, double r0, double r1) {
  Curve c;
  for (int i = 0; i <= 400; ++i) {
    const double e = 0.001 * i;
    c.eps_a.push_back(e);
    c.eps_v.push_back(a * e + b * e * e);
    c.qp.push_back(r0 + r1 * e);
    c.p.push_back(1e6);
  }
  return c;
}

TEST(CriticalState, ASteadyEndIsReachedWithItsMeansAndSlopes) {
  const Curve c = curve(-0.01, 0, 0.3, 0.05);
  const auto s = fdem::study::estimate_critical_state(c.eps_a, c.eps_v, c.qp, c.p);
  EXPECT_TRUE(s.reached);
  EXPECT_NEAR(s.eps_from, 0.2, 1e-12);
  EXPECT_EQ(s.rows, 201);
  EXPECT_NEAR(s.dilatancy, -0.01, 1e-9);
  EXPECT_NEAR(s.stress_ratio_rate, 0.05, 1e-9);
  EXPECT_NEAR(s.q_over_p, 0.3 + 0.05 * 0.3, 1e-9);
  EXPECT_NEAR(s.eps_v, -0.01 * 0.3, 1e-9);
  EXPECT_NEAR(s.p, 1e6, 1e-6);
}

TEST(CriticalState, StillDilatingOrStillSofteningIsNotReached) {
  // dε_v/dε_a = -0.2 + 2·0.1·ε: -0.14 at the window's middle, past 0.05.
  const Curve dilating = curve(-0.2, 0.1, 0.3, 0);
  auto s = fdem::study::estimate_critical_state(dilating.eps_a, dilating.eps_v, dilating.qp, dilating.p);
  EXPECT_FALSE(s.reached);
  EXPECT_NEAR(s.dilatancy, -0.2 + 2 * 0.1 * 0.3, 1e-9);
  const Curve softening = curve(0, 0, 0.6, -0.5);
  EXPECT_FALSE(fdem::study::estimate_critical_state(softening.eps_a, softening.eps_v, softening.qp, softening.p).reached);
  // Looser thresholds take it.
  fdem::study::CriticalStateCriteria loose;
  loose.max_stress_ratio_rate = 0.6;
  EXPECT_TRUE(fdem::study::estimate_critical_state(softening.eps_a, softening.eps_v, softening.qp, softening.p, loose).reached);
}

TEST(CriticalState, ACurveShorterThanTheWindowHasNoEstimate) {
  Curve c = curve(0, 0, 0.3, 0);
  c.eps_a.resize(50), c.eps_v.resize(50), c.qp.resize(50), c.p.resize(50);
  const auto s = fdem::study::estimate_critical_state(c.eps_a, c.eps_v, c.qp, c.p);
  EXPECT_FALSE(s.reached);
  EXPECT_EQ(s.rows, 0);
}

TEST(CriticalState, VoidRatioAndStiffnessNumber) {
  // φ0 = 0.8 and no volume change: e = 0.25; dilated by 5 %: φ = 0.8/1.05.
  EXPECT_DOUBLE_EQ(fdem::study::void_ratio(0.8, 0), 0.25);
  EXPECT_NEAR(fdem::study::void_ratio(0.8, -0.05), (1 - 0.8 / 1.05) / (0.8 / 1.05), 1e-15);
  // The study's contacts: kn 4e8 N/m, p 1 MPa, d 13 mm, t 1 m.
  EXPECT_NEAR(fdem::study::stiffness_number(4e8, 1e6, 0.013, 1), 30769.2, 0.1);
}

}  // namespace
