// A study as an ensemble: grouping of cases named the old way (d3_X, d3_X_seed2,
// d3_X_slow4) and the new way (d3_X_sK, d3_X_slow4_sK), duplicate seeds, mean curves on a
// common strain grid, and the claims as statistical tests with the odd/even halves.
#include "postproc/study/case_groups.h"
#include "postproc/study/ensemble_claims.h"
#include "postproc/study/ensemble_curves.h"
#include "postproc/study/paper_claims.h"

#include "test_study_synthetic.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fdem::study;
using synthetic::Law;

namespace {

StudyCase named(const std::string& name, double d3, int seed, CaseRole role = CaseRole::main,
                double rate_factor = 1, bool done = true) {
  StudyCase c;
  c.name = name;
  c.d3 = d3;
  c.seed = seed;
  c.role = role;
  c.rate_factor = rate_factor;
  c.done = done;
  return c;
}

Claim claim(const std::vector<Claim>& claims, int number) {
  for (const auto& c : claims)
    if (c.number == number) return c;
  throw std::runtime_error("no claim");
}

}  // namespace

TEST(StudyEnsembleGroups, OldAndNewNamesGroupByD3AndRate) {
  const std::vector<StudyCase> cases = {
      named("d3_0.12", 0.12, 1),                                  // old, seed 1
      named("d3_0.12_seed2", 0.12, 2, CaseRole::scatter),         // old scatter
      named("d3_0.12_slow4", 0.12, 1, CaseRole::rate, 0.25),      // old rate
      named("d3_0.12_s3", 0.12, 3),                               // new
      named("d3_0.12_slow4_s3", 0.12, 3, CaseRole::rate, 0.25),   // new rate
      named("d3_0.00_s2", 0.0, 2),
      named("d3_0.00_s1", 0.0, 1),
      named("d3_0.06_s1", 0.06, 1, CaseRole::main, 1, false),     // unfinished
  };
  const auto groups = group_cases(cases);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].id, "d3_0.00");
  EXPECT_EQ(groups[0].seeds(), (std::vector<int>{1, 2}));  // sorted by seed
  EXPECT_EQ(groups[1].id, "d3_0.12");
  EXPECT_EQ(groups[1].label, "D3=0.12");
  EXPECT_EQ(groups[1].seeds(), (std::vector<int>{1, 2, 3}));
  EXPECT_FALSE(groups[1].slow);
  EXPECT_EQ(groups[2].id, "d3_0.12_slow4");
  EXPECT_EQ(groups[2].label, "D3=0.12 rate/4");
  EXPECT_EQ(groups[2].title, "D_3=0.12(rate/4)");
  EXPECT_TRUE(groups[2].slow);
  EXPECT_EQ(groups[2].seeds(), (std::vector<int>{1, 3}));
  // The unfinished case is in no group, but its group is found by D3 and rate.
  EXPECT_EQ(find_group(groups, cases[7]), nullptr);
  EXPECT_EQ(find_group(groups, cases[4]), &groups[2]);
  EXPECT_EQ(group_id(cases[7]), "d3_0.06");
  EXPECT_TRUE(is_ensemble(groups));
  EXPECT_EQ(seeds_description(groups), "1–3");
  // Odd / even seeds of the default rate.
  EXPECT_EQ(default_rate_cases(cases).size(), 5u);
  EXPECT_EQ(default_rate_cases(cases, 1).size(), 3u);  // d3_0.12, d3_0.12_s3, d3_0.00_s1
  EXPECT_EQ(default_rate_cases(cases, 0).size(), 2u);
}

TEST(StudyEnsembleGroups, OneSeedAtAnyD3IsASingleSample) {
  const std::vector<StudyCase> cases = {named("d3_0.00", 0.0, 1), named("d3_0.12", 0.12, 1),
                                        named("d3_0.12_seed2", 0.12, 2, CaseRole::scatter)};
  EXPECT_FALSE(is_ensemble(group_cases(cases)));
  EXPECT_EQ(seeds_description(group_cases(cases)), "1, 2");
  EXPECT_FALSE(is_ensemble(group_cases({})));
}

TEST(StudyEnsembleGroups, DuplicateSeedKeepsTheFinishedThenTheNewName) {
  auto r = drop_duplicate_seeds({named("d3_0.12", 0.12, 1), named("d3_0.12_s1", 0.12, 1),
                                 named("d3_0.12_s2", 0.12, 2),
                                 named("d3_0.12_slow4", 0.12, 1, CaseRole::rate, 0.25)});
  ASSERT_EQ(r.kept.size(), 3u);
  EXPECT_EQ(r.kept[0].name, "d3_0.12_s1");
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("d3_0.12 left out"), std::string::npos) << r.notes[0];
  // An unfinished new-named case loses to the finished old one.
  r = drop_duplicate_seeds({named("d3_0.12", 0.12, 1),
                            named("d3_0.12_s1", 0.12, 1, CaseRole::main, 1, false)});
  ASSERT_EQ(r.kept.size(), 1u);
  EXPECT_EQ(r.kept[0].name, "d3_0.12");
}

TEST(StudyEnsembleCurves, ResampleInterpolatesAndStaysInside) {
  const auto y = resample({0, 1, 2}, {0, 10, 40}, {-1, 0, 0.5, 1, 1.5, 2, 3});
  ASSERT_EQ(y.size(), 7u);
  EXPECT_TRUE(std::isnan(y[0]));
  EXPECT_DOUBLE_EQ(y[1], 0);
  EXPECT_DOUBLE_EQ(y[2], 5);
  EXPECT_DOUBLE_EQ(y[3], 10);
  EXPECT_DOUBLE_EQ(y[4], 25);
  EXPECT_DOUBLE_EQ(y[5], 40);
  EXPECT_TRUE(std::isnan(y[6]));
  EXPECT_TRUE(std::isnan(resample({0, 1, 2}, {0, NAN, 2}, {0.5})[0]));
}

TEST(StudyEnsembleCurves, MeanAndStandardErrorOnTheCommonStrainRange) {
  // Two seeds y = a·ε sampled differently, over [0, 0.3] and [0, 0.2]: on the common
  // range [0, 0.2] the mean is 1.5·ε and the standard error sd/√2 = 0.5·ε.
  auto curve = [](double a, int rows, double end) {
    StudyCase c;
    c.shear.names = {"eps_a", "q_over_p"};
    c.shear.values.assign(2, {});
    for (int i = 0; i < rows; ++i) {
      const double e = end * i / (rows - 1);
      c.shear.values[0].push_back(e);
      c.shear.values[1].push_back(a * e);
    }
    return c;
  };
  const StudyCase a = curve(1, 31, 0.3), b = curve(2, 17, 0.2);
  const CsvColumns m = mean_curves({&a, &b}, {"q_over_p", "a_c"}, 11);
  EXPECT_FALSE(m.has("a_c"));  // not in every case
  ASSERT_EQ(m.rows(), 11u);
  EXPECT_DOUBLE_EQ(m.col("eps_a").front(), 0.0);
  EXPECT_DOUBLE_EQ(m.col("eps_a").back(), 0.2);
  for (std::size_t k = 0; k < m.rows(); ++k) {
    const double e = m.col("eps_a")[k];
    EXPECT_NEAR(m.col("q_over_p")[k], 1.5 * e, 1e-12) << k;
    EXPECT_NEAR(m.col("q_over_p_se")[k], 0.5 * e, 1e-12) << k;
    EXPECT_EQ(m.col("n")[k], 2);
  }
  const std::string csv = curves_csv(m);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "eps_a,n,q_over_p,q_over_p_se");
}

TEST(StudyEnsembleClaims, AllNineHoldOnAnEnsembleWithThePaperTrends) {
  Law law;
  law.seed_noise = 0.01;
  const auto cases = synthetic::ensemble_study(law, 6);
  ASSERT_TRUE(is_ensemble(group_cases(cases)));
  const auto claims = evaluate_paper_claims(cases);
  ASSERT_EQ(claims.size(), 9u);
  for (const auto& c : claims) {
    EXPECT_EQ(c.verdict, Verdict::holds) << "claim " << c.number << ": " << c.evidence
                                         << "\nhalves: " << c.halves;
    EXPECT_FALSE(c.reading.empty());
    EXPECT_FALSE(c.test.empty());
    EXPECT_NE(c.halves.find("odd seeds"), std::string::npos) << c.halves;
  }
  // The trend claims state slope and interval.
  EXPECT_NE(claim(claims, 1).evidence.find("slope "), std::string::npos);
  EXPECT_NE(claim(claims, 1).evidence.find("n = 30, 28 dof"), std::string::npos)
      << claim(claims, 1).evidence;
  EXPECT_NE(claim(claims, 1).test.find("n − 2"), std::string::npos);
}

TEST(StudyEnsembleClaims, ReversedTrendDoesNotHoldAndNoTrendIsNotResolved) {
  Law law;
  law.seed_noise = 0.05;
  law.peak_slope = -0.5;     // claim 1 reversed
  law.residual_slope = 0.0;  // claim 4: no trend, only seed noise
  const auto claims = evaluate_paper_claims(synthetic::ensemble_study(law, 4));
  EXPECT_EQ(claim(claims, 1).verdict, Verdict::does_not_hold) << claim(claims, 1).evidence;
  EXPECT_EQ(claim(claims, 4).verdict, Verdict::not_resolved) << claim(claims, 4).evidence;
  EXPECT_EQ(claim(claims, 9).verdict, Verdict::holds);
}

TEST(StudyEnsembleClaims, AVerdictThatAHalfDoesNotReplicateIsNotResolved) {
  // Odd seeds: peak q/p rises by 1 per unit D3; even seeds: flat. All seeds together
  // resolve a positive slope (0.5 ± 0.48), the even half does not.
  std::vector<StudyCase> cases;
  Law law;
  for (int s = 1; s <= 4; ++s)
    for (double d3 : {0.0, 0.06, 0.12, 0.18}) {
      StudyCase c = synthetic::make_case(law, fmt::format("d3_{:.2f}_s{}", d3, s), d3, s);
      c.metrics.peak_qp = 0.5 + (s % 2 ? d3 : 0.0) + 1e-4 * synthetic::pseudo_uniform(d3, s);
      cases.push_back(c);
    }
  const std::vector<const StudyCase*> all = default_rate_cases(cases);
  ASSERT_EQ(ensemble_claim_parts(1, all)[0].verdict, Verdict::holds);
  ASSERT_EQ(ensemble_claim_parts(1, default_rate_cases(cases, 1))[0].verdict, Verdict::holds);
  ASSERT_EQ(ensemble_claim_parts(1, default_rate_cases(cases, 0))[0].verdict,
            Verdict::not_resolved);
  const Claim c1 = claim(evaluate_paper_claims(cases), 1);
  EXPECT_EQ(c1.verdict, Verdict::not_resolved);
  EXPECT_NE(c1.evidence.find("all seeds holds, not replicated in both halves"), std::string::npos)
      << c1.evidence;
  EXPECT_NE(c1.halves.find("odd seeds holds"), std::string::npos) << c1.halves;
}

TEST(StudyEnsembleClaims, StiffnessAgainstDiscsUsesWelchPerIrregularD3) {
  Law law;
  law.seed_noise = 0.02;
  // 6 seeds: each half has 3 per D3, enough for its own Welch interval to resolve
  // D3 = 0.02 (5 % stiffer than the discs).
  auto cases = synthetic::ensemble_study(law, 6, false);
  const Claim stiffer = claim(evaluate_paper_claims(cases), 2);
  EXPECT_EQ(stiffer.verdict, Verdict::holds) << stiffer.evidence << "\nhalves: " << stiffer.halves;
  // Make one irregular D3 as soft as the discs: not stiffer → the claim fails there.
  for (auto& c : cases)
    if (std::fabs(c.d3 - 0.06) < 1e-9) c.metrics.stiffness_q = 0.5 * c.metrics.stiffness_q;
  const Claim c2 = claim(evaluate_paper_claims(cases), 2);
  EXPECT_EQ(c2.verdict, Verdict::does_not_hold) << c2.evidence;
  EXPECT_NE(c2.evidence.find("Welch"), std::string::npos);
}

// One seed per D3 gets the ensemble's tests, in the same words, and decides nothing: a
// trend's interval needs the scatter of several seeds, the halves cases of both parities.
TEST(StudyEnsembleClaims, ASingleSeedStudyGetsTheSameTestsAndDecidesNothing) {
  const auto cases = synthetic::default_study(Law{});
  ASSERT_FALSE(is_ensemble(group_cases(cases)));
  const auto claims = evaluate_paper_claims(cases);
  const auto ens = evaluate_paper_claims(synthetic::ensemble_study(Law{}, 2));
  ASSERT_EQ(claims.size(), ens.size());
  for (std::size_t i = 0; i < claims.size(); ++i) {
    EXPECT_EQ(claims[i].statement, ens[i].statement);
    EXPECT_EQ(claims[i].test, ens[i].test);
    EXPECT_TRUE(claims[i].verdict == Verdict::not_resolved || claims[i].verdict == Verdict::not_tested)
        << claims[i].number << ": " << verdict_name(claims[i].verdict) << "\n" << claims[i].evidence;
    EXPECT_FALSE(claims[i].halves.empty());
  }
}

TEST(StudyEnsembleClaims, RateEnsemblePairsSlowAndDefaultBySeed) {
  Law law;
  law.seed_noise = 0.03;
  const auto r = compare_rates_ensemble(synthetic::ensemble_study(law, 4));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].d3, 0.12, 1e-12);
  EXPECT_DOUBLE_EQ(r[0].rate_factor, 0.25);
  EXPECT_EQ(r[0].seeds, (std::vector<int>{1, 2, 3, 4}));
  for (const auto& row : r[0].rows) {
    if (row.metric != std::string("peak_qp")) continue;
    // The synthetic slow case is 0.15 % higher than its own seed: a paired difference
    // resolves it although the seed scatter (3 %) is twenty times larger.
    EXPECT_EQ(row.difference.n, 4);
    EXPECT_GT(row.difference.mean, 0);
    EXPECT_EQ(row.effect, Verdict::holds);
    EXPECT_GT(row.reference.sd, 10 * row.difference.sd);
  }
}
