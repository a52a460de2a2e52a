// The verdict rule of an ensemble's claims (verdict_rule.h, docs/study_howto.md "The
// verdict rule") on synthetic data whose answers are known: intervals on the claimed
// side, on the other side and straddling; the replication of a part by the odd and even
// halves and the combination of parts in every 3 × 3 case; and the rule's monotonicity —
// over every combination of verdicts, on random intervals narrowed inside themselves, and
// on random ensembles to which seeds with the same mean are added. Random draws come from
// fixed RNG seeds: every run tests the same cases.
#include "postproc/study/case_groups.h"
#include "postproc/study/ensemble_claims.h"
#include "postproc/study/ensemble_stats.h"
#include "postproc/study/verdict_rule.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

using namespace fdem::study;

namespace {

constexpr Verdict H = Verdict::holds, N = Verdict::does_not_hold, R = Verdict::not_resolved,
                  T = Verdict::not_tested;
constexpr Verdict kDecidable[3] = {H, N, R};  // the rows and columns of the 3 × 3 tables

bool decided(Verdict v) { return v == H || v == N; }

// Evidence order: not tested (no interval) below not resolved below the decided verdicts.
// True if `after` can follow `before` when every interval narrows inside itself.
bool refines(Verdict before, Verdict after) {
  if (before == T) return true;
  if (before == R) return after != T;
  return after == before;
}

// The property of the rule: a decided verdict stays what it was.
bool not_weaker(Verdict before, Verdict after) { return !decided(before) || after == before; }

PartVerdicts replicated_part(Verdict v) { return {v, v, v}; }

// Per-D3 samples of the study's D3 values, 4 seeds each, for the interval tests.
const std::vector<double> kD3 = {0, 0.02, 0.06, 0.12, 0.18};

SlopeFit slope_of(double slope, double noise) {
  std::vector<double> x, y;
  for (int seed = 0; seed < 4; ++seed)
    for (double d3 : kD3) {
      x.push_back(d3);
      y.push_back(1 + slope * d3 + noise * (seed % 2 ? 1 : -1));
    }
  return fit_slope(x, y);
}

}  // namespace

TEST(StudyVerdictRule, IntervalOnTheClaimedSideHolds) {
  const SlopeFit rising = slope_of(2, 0.01);  // slope 2, interval about ±0.1
  EXPECT_EQ(sign_verdict(rising.low, rising.high, +1), H);
  const SlopeFit falling = slope_of(-2, 0.01);
  EXPECT_EQ(sign_verdict(falling.low, falling.high, -1), H);
  const DifferenceInterval stiffer = welch_difference({10, 11, 12}, {1, 2, 3});
  EXPECT_EQ(sign_verdict(stiffer.low, stiffer.high, +1), H);
  const SampleStats small = sample_stats({0.05, 0.06, 0.04, 0.05});
  EXPECT_EQ(bound_verdict(small.low, small.high, 0.1), H);
  const SampleStats near_one = sample_stats({0.1, -0.1, 0.0});  // log ratios near 0
  EXPECT_EQ(band_verdict(near_one.low, near_one.high, -std::log(2), std::log(2)), H);
}

TEST(StudyVerdictRule, IntervalOnTheOtherSideDoesNotHold) {
  const SlopeFit rising = slope_of(2, 0.01);
  EXPECT_EQ(sign_verdict(rising.low, rising.high, -1), N);
  const DifferenceInterval softer = welch_difference({1, 2, 3}, {10, 11, 12});
  EXPECT_EQ(sign_verdict(softer.low, softer.high, +1), N);
  const SampleStats large = sample_stats({0.2, 0.21, 0.19});
  EXPECT_EQ(bound_verdict(large.low, large.high, 0.1), N);
  const SampleStats far_above = sample_stats({2, 2.1, 1.9});
  EXPECT_EQ(band_verdict(far_above.low, far_above.high, -std::log(2), std::log(2)), N);
  const SampleStats far_below = sample_stats({-2, -2.1, -1.9});
  EXPECT_EQ(band_verdict(far_below.low, far_below.high, -std::log(2), std::log(2)), N);
}

TEST(StudyVerdictRule, IntervalThatStraddlesIsNotResolved) {
  const SlopeFit flat = slope_of(0, 0.05);
  ASSERT_LT(flat.low, 0);
  ASSERT_GT(flat.high, 0);
  EXPECT_EQ(sign_verdict(flat.low, flat.high, +1), R);
  EXPECT_EQ(sign_verdict(flat.low, flat.high, -1), R);
  const DifferenceInterval same = welch_difference({1, 2, 3}, {1.5, 2, 2.5});
  EXPECT_EQ(sign_verdict(same.low, same.high, +1), R);
  const SampleStats wide = sample_stats({0.05, 0.15});
  EXPECT_EQ(bound_verdict(wide.low, wide.high, 0.1), R);
  const SampleStats edge = sample_stats({0.5, 0.9});
  EXPECT_EQ(band_verdict(edge.low, edge.high, -std::log(2), std::log(2)), R);
  // Too few values for an interval: not tested (the widest interval).
  const SampleStats one = sample_stats({0.05});
  EXPECT_EQ(bound_verdict(one.low, one.high, 0.1), T);
}

TEST(StudyVerdictRule, HalvesReplicateAPartInEvery3x3Case) {
  // Rows: odd seeds holds, does not hold, not resolved; columns: even seeds, the same.
  const Verdict all_hold[3][3] = {{H, R, R}, {R, R, R}, {R, R, R}};
  const Verdict all_fail[3][3] = {{R, R, R}, {R, N, R}, {R, R, R}};
  const Verdict all_unresolved[3][3] = {{R, R, R}, {R, R, R}, {R, R, R}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Verdict odd = kDecidable[i], even = kDecidable[j];
      const std::string at = fmt::format("odd {}, even {}", verdict_name(odd), verdict_name(even));
      EXPECT_EQ(replicated_verdict({H, odd, even}), all_hold[i][j]) << at;
      EXPECT_EQ(replicated_verdict({N, odd, even}), all_fail[i][j]) << at;
      EXPECT_EQ(replicated_verdict({R, odd, even}), all_unresolved[i][j]) << at;
    }
}

TEST(StudyVerdictRule, PartsCombineLikeAMinimumInEvery3x3Case) {
  // Rows: part 1 holds, does not hold, not resolved; columns: part 2, the same.
  const Verdict claim[3][3] = {{H, N, R}, {N, N, N}, {R, N, R}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_EQ(combine_verdicts({replicated_part(kDecidable[i]), replicated_part(kDecidable[j])}),
                claim[i][j])
          << verdict_name(kDecidable[i]) << ", " << verdict_name(kDecidable[j]);
  EXPECT_EQ(combine_verdicts({replicated_part(H), replicated_part(H), replicated_part(H)}), H);
  EXPECT_EQ(combine_verdicts({replicated_part(H), replicated_part(R), replicated_part(N)}), N);
}

TEST(StudyVerdictRule, HalvesAndPartsTogetherInEvery3x3Case) {
  // Part 1 holds and is replicated; part 2 holds on all seeds, its halves as the table:
  // the claim is what part 2's replication is.
  const Verdict with_holding[3][3] = {{H, R, R}, {R, R, R}, {R, R, R}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const PartVerdicts second{H, kDecidable[i], kDecidable[j]};
      EXPECT_EQ(combine_verdicts({replicated_part(H), second}), with_holding[i][j]) << i << j;
      // A part that fails on all seeds and on both halves fails the claim, whatever the
      // halves of the other part say.
      EXPECT_EQ(combine_verdicts({replicated_part(N), second}), N) << i << j;
    }
}

TEST(StudyVerdictRule, NoIntervalIsNoReplication) {
  EXPECT_EQ(replicated_verdict({T, T, T}), T);  // no data at all
  EXPECT_EQ(replicated_verdict({H, H, T}), R);  // a half with one seed per D3
  EXPECT_EQ(replicated_verdict({N, T, T}), R);  // no seed of one parity: no halves
  EXPECT_EQ(combine_verdicts({replicated_part(H), {T, T, T}}), T);
  EXPECT_EQ(combine_verdicts({replicated_part(N), {T, T, T}}), N);
  EXPECT_EQ(combine_verdicts({replicated_part(R), {T, T, T}}), R);
  EXPECT_EQ(combine_verdicts({}), T);
}

// The two cases that showed the old rule non-monotone: all seeds hold, the halves both unresolved (claim 6) or one
// holding (claim 2). The second has more evidence and must not get the weaker verdict.
TEST(StudyVerdictRule, MoreResolvedHalvesNeverGiveAWeakerVerdict) {
  const Verdict both_unresolved = combine_verdicts({{H, R, R}});
  const Verdict one_holds = combine_verdicts({{H, R, H}});
  const Verdict both_hold = combine_verdicts({{H, H, H}});
  EXPECT_EQ(both_unresolved, R);
  EXPECT_EQ(one_holds, R);
  EXPECT_EQ(both_hold, H);
  EXPECT_TRUE(not_weaker(both_unresolved, one_holds));
  EXPECT_TRUE(not_weaker(one_holds, both_hold));
}

// Every verdict of two parts on all seeds and both halves (4^6 cases), against every
// verdict that more evidence can give each of them: the claim's decided verdict stays.
TEST(StudyVerdictRule, MonotoneOverEveryCombinationOfVerdicts) {
  const Verdict all[4] = {H, N, R, T};
  long checked = 0;
  for (int before = 0; before < 4096; ++before) {
    Verdict b[6];
    for (int k = 0, code = before; k < 6; ++k, code /= 4) b[k] = all[code % 4];
    const Verdict claim_before = combine_verdicts({{b[0], b[1], b[2]}, {b[3], b[4], b[5]}});
    for (int after = 0; after < 4096; ++after) {
      Verdict a[6];
      bool possible = true;
      for (int k = 0, code = after; k < 6; ++k, code /= 4) {
        a[k] = all[code % 4];
        possible = possible && refines(b[k], a[k]);
      }
      if (!possible) continue;
      ++checked;
      const Verdict claim_after = combine_verdicts({{a[0], a[1], a[2]}, {a[3], a[4], a[5]}});
      ASSERT_TRUE(not_weaker(claim_before, claim_after))
          << verdict_name(claim_before) << " → " << verdict_name(claim_after) << " (case "
          << before << " → " << after << ")";
    }
  }
  EXPECT_EQ(checked, 531441);  // (4 + 3 + 1 + 1)^6: T, R, H, N refine to 4, 3, 1, 1
}

// Random intervals (a slope's against 0, a mean's against a band), each on all seeds and
// on both halves, then each narrowed to a random interval inside it: no verdict weakens.
TEST(StudyVerdictRule, MonotoneWhenEveryIntervalNarrowsInsideItself) {
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> u(0, 1);
  int resolved = 0;  // trials whose claim went from not resolved to decided
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<PartVerdicts> before(2), after(2);
    for (int part = 0; part < 2; ++part) {
      Verdict* vb[3] = {&before[part].all, &before[part].odd, &before[part].even};
      Verdict* va[3] = {&after[part].all, &after[part].odd, &after[part].even};
      for (int s = 0; s < 3; ++s) {
        const double centre = 2 * u(rng) - 1, half_width = u(rng);
        const double lo = centre - half_width, hi = centre + half_width;
        double a = lo + (hi - lo) * u(rng), b = lo + (hi - lo) * u(rng);
        if (a > b) std::swap(a, b);
        const auto verdict = [part](double l, double h) {
          return part == 0 ? sign_verdict(l, h, +1) : band_verdict(l, h, -0.5, 0.5);
        };
        *vb[s] = verdict(lo, hi);
        *va[s] = verdict(a, b);
        ASSERT_TRUE(not_weaker(*vb[s], *va[s])) << trial;
      }
    }
    const Verdict cb = combine_verdicts(before), ca = combine_verdicts(after);
    ASSERT_TRUE(not_weaker(cb, ca)) << "trial " << trial << ": " << verdict_name(cb) << " → "
                                    << verdict_name(ca);
    resolved += !decided(cb) && decided(ca);
  }
  EXPECT_GT(resolved, 100);  // the narrowing does resolve claims: the test is not idle
}

namespace {

// One metric of a synthetic ensemble: value = intercept + slope·D3 + noise·z (z standard
// normal) per case, or disc_mean + disc_noise·z for the discs if disc_mean is set; `set`
// writes it into the case's metrics.
struct Quantity {
  double intercept = 1, slope = 0, noise = 0;
  std::function<void(CaseMetrics&, double)> set;
  double disc_mean = std::nan(""), disc_noise = 0;
  double value(double d3, double z) const {
    if (d3 == 0 && !std::isnan(disc_mean)) return disc_mean + disc_noise * z;
    return intercept + slope * d3 + noise * z;
  }
};

StudyCase ensemble_case(double d3, int seed) {
  StudyCase c;
  c.name = fmt::format("d3_{:.2f}_s{}", d3, seed);
  c.d3 = d3;
  c.seed = seed;
  c.done = true;
  return c;
}

// The metrics every claim reads, with random trends around what the claims test: slopes
// of either sign or none, means near the tolerances, the discs' M_b near 0.01 × the
// irregular grains'. peak a_c has no noise, so that the relative rise
// a_t/ā_t0 − a_c/ā_c0 scatters exactly as a_t does and the added seeds narrow its
// interval as they narrow a_t's. The rise strain is exp(value) against a transition
// strain of 1: claim 8c tests the mean log ratio.
std::vector<Quantity> random_quantities(std::mt19937& rng) {
  std::normal_distribution<double> z(0, 1);
  const auto trend = [&](double intercept, double noise,
                         std::function<void(CaseMetrics&, double)> set) {
    return Quantity{intercept, 6 * noise * z(rng), noise, std::move(set)};
  };
  const auto field = [](MetricField f) {
    return [f](CaseMetrics& m, double v) { m.*f = v; };
  };
  std::vector<Quantity> q;
  for (MetricField f : {&CaseMetrics::peak_qp, &CaseMetrics::residual_qp,
                        &CaseMetrics::max_contraction, &CaseMetrics::dilation_rate,
                        &CaseMetrics::peak_an, &CaseMetrics::peak_at, &CaseMetrics::stiffness_q,
                        &CaseMetrics::final_rotation_mobility})
    q.push_back(trend(1, 0.02, field(f)));
  Quantity mb = trend(1, 0.02, field(&CaseMetrics::mb_plateau));
  mb.disc_mean = std::max(0.004, 0.01 * (1 + 0.3 * z(rng)));
  mb.disc_noise = 0.0005;
  q.push_back(mb);
  q.push_back(trend(1, 0.0, field(&CaseMetrics::peak_ac)));
  q.push_back(trend(0.1 + 0.02 * z(rng), 0.02, field(&CaseMetrics::sff_rel)));
  q.push_back(trend(0.2 + 0.05 * z(rng), 0.03, field(&CaseMetrics::mb_plateau_rel_std)));
  q.push_back(trend(0.7 * z(rng), 0.2, [](CaseMetrics& m, double v) {
    m.mb_rise_strain = std::exp(v);
    m.eps_at_max_contraction = 1;
  }));
  return q;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

double sd_of(const std::vector<double>& v) {
  const double m = mean_of(v);
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / (v.size() - 1));
}

}  // namespace

// Random ensembles of seeds 1–4 at the study's five D3 (random trends, 300 of them), then
// seeds 5–8 added with the same mean: at every D3 and for every metric, seeds 5 and 7 at
// m_odd ± d, seeds 6 and 8 at m_even ± d (m: the half's mean of seeds 1–4), d a random
// fraction (≤ ½) of the smallest of the two halves' and all seeds' sd and of |m|. Every
// mean, difference and slope then stays where it was while its sd does not grow and n
// doubles, so every interval narrows inside itself. No verdict may weaken: not that of a
// part on any sample, nor that of a claim.
TEST(StudyVerdictRule, SeedsWithTheSameMeanNeverWeakenAVerdict) {
  std::mt19937 rng(20251225);
  std::normal_distribution<double> z(0, 1);
  std::uniform_real_distribution<double> fraction(0, 0.5);
  int decided_claims = 0, resolved_claims = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const auto quantities = random_quantities(rng);
    std::vector<StudyCase> four, eight;
    for (int seed = 1; seed <= 8; ++seed)
      for (double d3 : kD3) (seed <= 4 ? four : eight).push_back(ensemble_case(d3, seed));
    for (const auto& q : quantities)
      for (std::size_t i = 0; i < kD3.size(); ++i) {
        std::vector<double> odd, even, all;
        for (int seed = 1; seed <= 4; ++seed) {
          const double v = q.value(kD3[i], z(rng));
          q.set(four[(seed - 1) * kD3.size() + i].metrics, v);
          (seed % 2 ? odd : even).push_back(v);
          all.push_back(v);
        }
        const double m_odd = mean_of(odd), m_even = mean_of(even);
        const double d = fraction(rng) * std::min({sd_of(odd), sd_of(even), sd_of(all),
                                                   std::fabs(m_odd), std::fabs(m_even)});
        const double added[4] = {m_odd + d, m_even + d, m_odd - d, m_even - d};  // seeds 5–8
        for (int k = 0; k < 4; ++k) q.set(eight[k * kD3.size() + i].metrics, added[k]);
      }
    for (std::size_t k = 0; k < four.size(); ++k) eight.push_back(four[k]);

    const auto before = evaluate_paper_claims(four), after = evaluate_paper_claims(eight);
    ASSERT_EQ(before.size(), 9u);
    ASSERT_EQ(after.size(), 9u);
    for (std::size_t c = 0; c < before.size(); ++c) {
      const int number = before[c].number;
      for (int parity : {-1, 1, 0}) {
        const auto pb = ensemble_claim_parts(number, default_rate_cases(four, parity));
        const auto pa = ensemble_claim_parts(number, default_rate_cases(eight, parity));
        ASSERT_EQ(pb.size(), pa.size());
        for (std::size_t p = 0; p < pb.size(); ++p)
          ASSERT_TRUE(not_weaker(pb[p].verdict, pa[p].verdict))
              << "trial " << trial << ", claim " << number << ", " << pb[p].label
              << ", parity " << parity << ": " << pb[p].detail << " → " << pa[p].detail;
      }
      ASSERT_TRUE(not_weaker(before[c].verdict, after[c].verdict))
          << "trial " << trial << ", claim " << number << ": " << verdict_name(before[c].verdict)
          << " → " << verdict_name(after[c].verdict) << "\n" << before[c].evidence << "\n"
          << after[c].evidence;
      decided_claims += decided(before[c].verdict);
      resolved_claims += !decided(before[c].verdict) && decided(after[c].verdict);
    }
  }
  // The ensembles exercise the rule: claims decided at 4 seeds, and claims that 8 seeds
  // resolve.
  EXPECT_GT(decided_claims, 100);
  EXPECT_GT(resolved_claims, 100);
}
