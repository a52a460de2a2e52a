// The paper's claim checklist on synthetic ensembles (6 seeds per D3): with the paper's
// trends built in every claim holds (test_study_ensemble.cpp); reversing one trend makes
// exactly that claim not hold, and removing one (or scatter larger than it) leaves exactly
// that claim not resolved.
#include "postproc/study/ensemble_claims.h"

#include "test_study_synthetic.h"

#include <gtest/gtest.h>

using namespace fdem::study;
using synthetic::Law;

namespace {

Verdict verdict_of(const std::vector<Claim>& claims, int number) {
  for (const auto& c : claims)
    if (c.number == number) return c.verdict;
  ADD_FAILURE() << "no claim " << number;
  return Verdict::not_tested;
}

std::vector<Claim> claims_for(const Law& law) {
  return evaluate_paper_claims(synthetic::ensemble_study(law, 6));
}

}  // namespace

TEST(StudyClaims, EvidenceQuotesTheDecidingNumbers) {
  const auto claims = claims_for(Law{});
  EXPECT_NE(claims[0].evidence.find("D3=0.18"), std::string::npos) << claims[0].evidence;
  EXPECT_NE(claims[0].evidence.find("slope"), std::string::npos) << claims[0].evidence;
}

TEST(StudyClaims, ReversedPeakTrendFailsClaimOne) {
  Law law;
  law.peak_slope = -0.5;
  const auto claims = claims_for(law);
  EXPECT_EQ(verdict_of(claims, 1), Verdict::does_not_hold);
  EXPECT_EQ(verdict_of(claims, 4), Verdict::holds);
}

TEST(StudyClaims, LargeScatterMakesSmallTrendsInconclusive) {
  Law law;
  law.seed_noise = 0.5;  // seeds differ by up to 50 %
  EXPECT_EQ(verdict_of(claims_for(law), 1), Verdict::not_resolved);
}

TEST(StudyClaims, ResidualTrendIsCheckedSeparately) {
  Law law;
  law.residual_slope = 0;
  const auto claims = claims_for(law);
  EXPECT_EQ(verdict_of(claims, 4), Verdict::not_resolved);
  EXPECT_EQ(verdict_of(claims, 1), Verdict::holds);
}

TEST(StudyClaims, NoShapeEffectOnStiffnessLeavesClaimTwoUnresolved) {
  Law law;
  law.peak_slope = 0;  // same initial q slope for every D3
  EXPECT_EQ(verdict_of(claims_for(law), 2), Verdict::not_resolved);
}

TEST(StudyClaims, LessContractionFailsClaimThree) {
  Law law;
  law.contraction_slope = -0.4;
  EXPECT_EQ(verdict_of(claims_for(law), 3), Verdict::does_not_hold);
}

TEST(StudyClaims, TangentialShareConstantFailsClaimSixAndLeavesFiveUnresolved) {
  Law law;
  law.at_share_slope = 0;  // a_t, a_c, a_n all scale with q/p: a_n rises, a_t no faster
  const auto claims = claims_for(law);
  EXPECT_EQ(verdict_of(claims, 5), Verdict::not_resolved);  // a_t rises no faster than a_c
  EXPECT_EQ(verdict_of(claims, 6), Verdict::does_not_hold);  // a_n rises
}

TEST(StudyClaims, StressForceFabricMisfitFailsClaimSeven) {
  Law law;
  law.sff_misfit = 0.1;  // 10–20 % of peak q/p
  EXPECT_EQ(verdict_of(claims_for(law), 7), Verdict::does_not_hold);
  law.sff_misfit = 0.01;
  EXPECT_EQ(verdict_of(claims_for(law), 7), Verdict::holds);
}

TEST(StudyClaims, NonZeroDiscBlockingMomentFailsClaimEight) {
  Law law;
  law.mb_disc = 0.02;
  EXPECT_EQ(verdict_of(claims_for(law), 8), Verdict::does_not_hold);
}

TEST(StudyClaims, RotationRisingWithShapeFailsClaimNine) {
  Law law;
  law.rotation_slope = 0.5;
  EXPECT_EQ(verdict_of(claims_for(law), 9), Verdict::does_not_hold);
}

TEST(StudyClaims, MissingMicromechanicsColumnsAreNotTested) {
  Law law;
  law.with_micromechanics = false;
  const auto claims = claims_for(law);
  for (int n : {5, 6, 7, 8, 9}) EXPECT_EQ(verdict_of(claims, n), Verdict::not_tested) << n;
  EXPECT_EQ(verdict_of(claims, 1), Verdict::holds);
}

TEST(StudyClaims, RateComparisonPairsTheSlowCaseWithItsReference) {
  const auto rates = compare_rates(synthetic::default_study(Law{}));
  ASSERT_EQ(rates.size(), 1u);
  EXPECT_EQ(rates[0].reference, "d3_0.12");
  EXPECT_DOUBLE_EQ(rates[0].rate_factor, 0.25);
  EXPECT_NEAR(rates[0].peak_qp / rates[0].peak_qp_ref, 1.0015, 1e-6);
}
