// The speed-accuracy sweep's reduction (postproc/sweep) on synthetic KNOB.csv files whose
// answers are known: paired errors, failures, the margin from a study summary, the
// equivalence verdicts, the knee, the table and the chart data.
#include "postproc/sweep/sweep_report.h"
#include "temp_dir.h"  // tests/core
#include "test_files.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace fdem::sweep;

namespace {

const char* kHeader =
    "knob,value,d3,seed,n_grains,ranks,steps,wall_s,peak_qp,post_peak_qp,max_contraction,final_eps_v,mb_plateau,"
    "peak_ac,status\n";

std::string write(const fs::path& path, const std::string& text) {
  fdem::test::write_text(path, text);
  return path.string();
}

std::string row(const std::string& knob, const std::string& value, double d3, int seed, int n, double wall, double peak,
                double post, const std::string& status = "ok") {
  std::ostringstream o;
  o << knob << "," << value << "," << d3 << "," << seed << "," << n << ",1,1000," << wall << ",";
  if (status == "ok")
    o << peak << "," << post << ",0.002,-0.05,0.1,0.3,";
  else
    o << "nan,nan,nan,nan,nan,nan,";
  o << status << "\n";
  return o.str();
}

// dt_safety at 0.05 (reference), 0.1, 0.2 and 0.35 on D3 = 0.12 and 0, 3 seeds. Peak
// errors against the same seed at 0.05: 0.1 → +0.001 each, 0.2 → +`err02` ± 0.001, 0.35
// fails in two seeds. Costs (wall / 0.15): 600, 300, 150, 80.
std::string dt_sweep(double err02) {
  std::string s = kHeader;
  const double ref_peak[3] = {0.60, 0.62, 0.64}, ref_post[3] = {0.40, 0.41, 0.42};
  for (double d3 : {0.12, 0.0})
    for (int seed = 1; seed <= 3; ++seed) {
      const double p = ref_peak[seed - 1] - d3, r = ref_post[seed - 1];
      s += row("dt_safety", "0.05", d3, seed, 400, 90, p, r);
      s += row("dt_safety", "0.1", d3, seed, 400, 45, p + 0.001, r - 0.001);
      s += row("dt_safety", "0.2", d3, seed, 400, 22.5, p + err02 + 0.001 * (seed - 2), r + 0.002);
      s += row("dt_safety", "0.35", d3, seed, 400, 12, p, r, seed == 2 ? "ok" : "servo oscillation");
    }
  return s;
}

// Seeds of 400 and 2000 grains (no shared packings).
std::string size_sweep() {
  std::string s = kHeader;
  for (double d3 : {0.12, 0.0})
    for (int seed = 1; seed <= 3; ++seed) {
      s += row("n_grains", "2000", d3, seed, 2000, 400, 0.59 + 0.01 * seed, 0.38 + 0.02 * seed);
      s += row("n_grains", "400", d3, seed, 400, 80, 0.50 + 0.03 * seed, 0.40);
    }
  return s;
}

const SweepPoint& point(const std::vector<SweepPoint>& points, double value, double d3) {
  for (const auto& p : points)
    if (same_value(p.value, value) && same_value(p.d3, d3)) return p;
  throw std::runtime_error("no point");
}

}  // namespace

TEST(SweepSummary, PairedErrorsCostsAndFailures) {
  const fdem::test::TempDir d("sweep_paired");
  const auto points = summarize_sweep(read_sweep_csv(write(d / "dt.csv", dt_sweep(0.004))), 0.05, 0.15);
  ASSERT_EQ(points.size(), 8u);
  EXPECT_DOUBLE_EQ(points.front().d3, 0.12);  // clumps first, values ascending
  EXPECT_DOUBLE_EQ(points.front().value, 0.05);
  const auto& p01 = point(points, 0.1, 0.12);
  EXPECT_EQ(p01.n_ok, 3);
  EXPECT_NEAR(p01.error.at("peak_qp").mean, 0.001, 1e-12);
  EXPECT_NEAR(p01.error.at("peak_qp").se, 0.0, 1e-12);  // the packing's scatter cancels
  EXPECT_NEAR(p01.error.at("post_peak_qp").mean, -0.001, 1e-12);
  EXPECT_NEAR(p01.stats.at("peak_qp").sd, 0.02, 1e-12);  // while the seeds scatter by 0.02
  EXPECT_NEAR(p01.cost_per_strain, 300, 1e-9);
  const auto& p02 = point(points, 0.2, 0.12);
  EXPECT_NEAR(p02.error.at("peak_qp").mean, 0.004, 1e-12);
  EXPECT_NEAR(p02.error.at("peak_qp").se, 0.001 / std::sqrt(3.0), 1e-12);
  const auto& p035 = point(points, 0.35, 0.0);
  EXPECT_EQ(p035.n_cases, 3);
  EXPECT_EQ(p035.n_ok, 1);
  EXPECT_EQ(p035.failures.at("servo oscillation"), 2);
  EXPECT_FALSE(p035.all_ok());
  EXPECT_THROW(summarize_sweep(read_sweep_csv(d / "dt.csv"), 0.07, 0.15), std::invalid_argument);
}

// A study summary with four seeds per D3 whose steps are known: peak q/p 0.50, 0.52, 0.60,
// 0.61 (seed sd 0.0129 each), residual 0.30, 0.30, 0.36, 0.40 (sd 0.0026).
std::string study_summary(double peak_sd_scale = 1.0) {
  std::string s = "name,role,d3,seed,peak_qp,residual_qp\n";
  const double d3[4] = {0, 0.02, 0.06, 0.12}, peak[4] = {0.50, 0.52, 0.60, 0.61}, post[4] = {0.30, 0.30, 0.36, 0.40};
  const double dp[4] = {-0.015, -0.005, 0.005, 0.015}, dr[4] = {-0.003, -0.001, 0.001, 0.003};
  for (int k = 0; k < 4; ++k)
    for (int seed = 0; seed < 4; ++seed)
      s += fmt::format("c{}_{},main,{},{},{},{}\n", k, seed, d3[k], seed + 1, peak[k] + peak_sd_scale * dp[seed],
                       post[k] + dr[seed]);
  s += "r,rate,0.12,1,0.9,0.9\n";  // another role: left out
  return s;
}

TEST(SweepSummary, MarginAtEachD3IsAFractionOfItsSmallestResolvedDifference) {
  const fdem::test::TempDir d("sweep_margin");
  const std::string path = write(d / "summary.csv", study_summary());
  // Welch's interval of a difference of two D3 values: ± t(6 dof) · 0.0129 · sqrt(2/4) =
  // ± 0.0223 for peak q/p, ± 0.0045 for residual. Peak differences resolved: 0–0.06 (0.10),
  // 0–0.12 (0.11), 0.02–0.06 (0.08), 0.02–0.12 (0.09); not 0–0.02 (0.02) nor 0.06–0.12
  // (0.01). Residual: all but 0–0.02 (0); the smallest, 0.06–0.12, is 0.04.
  const Margin m = margin_from_study(path);
  ASSERT_EQ(m.by_d3.size(), 4u);
  EXPECT_NEAR(m.at(0).peak, 0.5 * 0.10, 1e-12);
  EXPECT_NEAR(m.at(0.02).peak, 0.5 * 0.08, 1e-12);
  EXPECT_NEAR(m.at(0.06).peak, 0.5 * 0.08, 1e-12);
  EXPECT_NEAR(m.at(0.12).peak, 0.5 * 0.09, 1e-12);  // its neighbour 0.06 is not resolved
  EXPECT_NEAR(m.at(0).post_peak, 0.5 * 0.06, 1e-12);
  EXPECT_NEAR(m.at(0.06).post_peak, 0.5 * 0.04, 1e-12);
  EXPECT_NEAR(m.at(0.12).post_peak, 0.5 * 0.04, 1e-12);
  EXPECT_NE(m.source.find("D3 0: peak 0.1000 (→ 0.06), post-peak 0.0600 (→ 0.06); D3 0.02: peak 0.0800 (→ 0.06)"),
            std::string::npos) << m.source;
  EXPECT_NE(m.source.find("; 16 cases of " + (d.path.filename() / "summary.csv").string()), std::string::npos)
      << m.source;
  EXPECT_NEAR(margin_from_study(path, 0.25).at(0).peak, 0.025, 1e-12);
  // Seeds ten times tighter resolve every peak difference: the nearest D3 sets each margin.
  const Margin tight = margin_from_study(write(d / "tight.csv", study_summary(0.1)));
  EXPECT_NEAR(tight.at(0).peak, 0.01, 1e-12);
  EXPECT_NEAR(tight.at(0.06).peak, 0.005, 1e-12);
  EXPECT_NEAR(tight.at(0.12).peak, 0.005, 1e-12);
  // Scatter that resolves nothing gives no margin, and says so.
  try {
    margin_from_study(write(d / "wide.csv", study_summary(20)));
    FAIL() << "a margin from differences that are not resolved";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("wide.csv: no difference of peak_qp between two D3 values is resolved"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(margin_from_study(write(d / "nocol.csv", "role,d3,peak_qp\nmain,0,0.5\n")), std::runtime_error);
}

TEST(SweepSummary, MarginOverSeveralStudiesIsTheSmallestAtEachD3) {
  const fdem::test::TempDir d("sweep_margin_studies");
  // The first study leaves 0.06-0.12 unresolved (D3 0.12's peak margin 0.045, from 0.02);
  // the tighter one resolves it (0.005). Post-peak margins are the same in both.
  const std::string loose = write(d / "loose.csv", study_summary()), tight = write(d / "tight.csv", study_summary(0.1));
  const Margin m = margin_from_studies({loose, tight});
  EXPECT_NEAR(m.at(0.12).peak, 0.005, 1e-12);
  EXPECT_NEAR(m.at(0.02).peak, 0.01, 1e-12);
  EXPECT_NEAR(m.at(0.12).post_peak, 0.02, 1e-12);
  EXPECT_EQ(margin_from_studies({tight, loose}).at(0).peak, m.at(0).peak);  // the order does not matter
  EXPECT_NE(m.source.find("the smallest at each D3 of the studies' margins"), std::string::npos) << m.source;
  EXPECT_NE(m.source.find("/loose.csv; and "), std::string::npos) << m.source;
  EXPECT_NE(m.source.find("/tight.csv"), std::string::npos) << m.source;
  // One study alone gives its own margin and source.
  EXPECT_EQ(margin_from_studies({loose}).source, margin_from_study(loose).source);
  // A D3 one study resolves from no other keeps the other's margin.
  std::string s = "name,role,d3,seed,peak_qp,residual_qp\n";
  const double spread[4] = {-1, -0.3, 0.3, 1};
  for (int seed = 0; seed < 4; ++seed)
    for (const auto& [d3, peak, post] : {std::tuple{0.0, 0.50, 0.30}, std::tuple{0.06, 0.60, 0.36}})
      s += fmt::format("c,main,{},{},{},{}\n", d3, seed + 1, peak + 0.001 * spread[seed], post + 0.001 * spread[seed]);
  for (int seed = 0; seed < 4; ++seed)
    s += fmt::format("c,main,0.12,{},{},{}\n", seed + 1, 0.61 + 0.3 * spread[seed], 0.4 + 0.3 * spread[seed]);
  const Margin with_noisy = margin_from_studies({write(d / "noisy.csv", s), loose});
  EXPECT_NEAR(with_noisy.at(0.12).peak, 0.045, 1e-12);
  EXPECT_THROW(margin_from_studies({}), std::invalid_argument);
}

TEST(SweepSummary, NoMarginAtAD3TheStudyLacksOrResolvesFromNoOther) {
  const fdem::test::TempDir d("sweep_margin_none");
  // D3 0 and 0.1 are resolved from each other; D3 0.2 scatters by ±0.3 and from neither.
  std::string s = "name,role,d3,seed,peak_qp,residual_qp\n";
  const double spread[4] = {-1, -0.3, 0.3, 1};
  for (int seed = 0; seed < 4; ++seed) {
    s += fmt::format("a{},main,0,{},{},{}\n", seed, seed + 1, 0.5 + 0.001 * spread[seed], 0.3 + 0.001 * spread[seed]);
    s += fmt::format("b{},main,0.1,{},{},{}\n", seed, seed + 1, 0.6 + 0.001 * spread[seed], 0.4 + 0.001 * spread[seed]);
    s += fmt::format("c{},main,0.2,{},{},{}\n", seed, seed + 1, 0.55 + 0.3 * spread[seed], 0.35 + 0.3 * spread[seed]);
  }
  const Margin m = margin_from_study(write(d / "partial.csv", s));
  EXPECT_NEAR(m.at(0.1).peak, 0.05, 1e-12);
  EXPECT_NEAR(m.at(0.1 + 1e-12).post_peak, 0.05, 1e-12);
  for (const double d3 : {0.2, 0.3}) {
    try {
      m.at(d3);
      FAIL() << "a margin at D3 " << d3;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(fmt::format("no margin at D3 = {:g}: the study {}", d3,
                                                       d3 == 0.2 ? "resolves no difference of its peak q/p"
                                                                 : "has no cases at that D3")),
                std::string::npos) << e.what();
    }
  }
}

// dt_sweep's errors at 0.2: peak err02 − 0.001, err02, err02 + 0.001 (mean err02, 95 %
// half-width t(2 dof) · 0.001/√3 = 0.0025), post-peak +0.002 on every seed; at 0.1:
// +0.001 and −0.001 on every seed (half-width 0).
Margin margins(MetricMargins clumps, MetricMargins discs) { return {{{0.12, clumps}, {0.0, discs}}, "test"}; }
const Margin kMargin = margins({0.008, 0.01}, {0.008, 0.01});

TEST(SweepSummary, KneeIsTheCheapestValueShownEquivalent) {
  const fdem::test::TempDir d("sweep_knee");
  // 0.004 + 0.0025 < 0.008: 0.2 is shown equivalent, the knee; 0.35 (cheaper) has failures.
  auto knee = find_knee(summarize_sweep(read_sweep_csv(write(d / "a.csv", dt_sweep(0.004))), 0.05, 0.15), kMargin);
  ASSERT_TRUE(knee.value_text);
  EXPECT_EQ(*knee.value_text, "0.2");
  EXPECT_NEAR(knee.cost, 300, 1e-9);  // 150 per D3
  ASSERT_EQ(knee.rejected.size(), 1u);
  EXPECT_NE(knee.rejected[0].find("0.35: 2 of 3 seeds failed"), std::string::npos) << knee.rejected[0];
  // 0.006 + 0.0025 > 0.008 > 0.006 − 0.0025: not resolved, and 4 seeds of this sd would
  // resolve it (t(3 dof) · 0.001/2 = 0.0016 < 0.002): the knee moves to 0.1.
  knee = find_knee(summarize_sweep(read_sweep_csv(write(d / "b.csv", dt_sweep(0.006))), 0.05, 0.15), kMargin);
  ASSERT_TRUE(knee.value_text);
  EXPECT_EQ(*knee.value_text, "0.1");
  ASSERT_EQ(knee.rejected.size(), 2u);
  EXPECT_NE(knee.rejected[0].find("0.2: D3 = 0.12: error peak +0.0060 ± 0.0025 (not resolved: 4 seeds would show "
                                  "it equivalent), post-peak +0.0020 ± 0.0000 (equivalent)"),
            std::string::npos)
      << knee.rejected[0];
  // A mean beyond the margin: no number of seeds shows it equivalent.
  knee = find_knee(summarize_sweep(read_sweep_csv(write(d / "c.csv", dt_sweep(0.03))), 0.05, 0.15), kMargin);
  EXPECT_NE(knee.rejected[0].find("peak +0.0300 ± 0.0025 (beyond)"), std::string::npos) << knee.rejected[0];
}

TEST(SweepSummary, EachD3IsJudgedAgainstItsOwnMargin) {
  const fdem::test::TempDir d("sweep_knee_per_d3");
  // 0.2's peak error is 0.004 ± 0.0025 at both D3: inside ±0.008, outside ±0.005.
  const auto points = summarize_sweep(read_sweep_csv(write(d / "a.csv", dt_sweep(0.004))), 0.05, 0.15);
  Knee knee = find_knee(points, margins({0.008, 0.01}, {0.005, 0.01}));
  ASSERT_TRUE(knee.value_text);
  EXPECT_EQ(*knee.value_text, "0.1");
  EXPECT_NE(knee.rejected[0].find("0.2: D3 = 0: error peak +0.0040 ± 0.0025 (not resolved"), std::string::npos)
      << knee.rejected[0];
  EXPECT_NE(knee.rejected[0].find("against ±0.0050, ±0.0100"), std::string::npos) << knee.rejected[0];
  knee = find_knee(points, margins({0.005, 0.01}, {0.008, 0.01}));
  EXPECT_NE(knee.rejected[0].find("0.2: D3 = 0.12: error peak"), std::string::npos) << knee.rejected[0];
  // A margin a hair above the mean (room 1e-5 for a paired sd of 0.001) is beyond any
  // number of seeds one would run, and the table says so instead of a count.
  knee = find_knee(points, margins({0.00401, 0.01}, {0.008, 0.01}));
  EXPECT_NE(knee.rejected[0].find("peak +0.0040 ± 0.0025 (not resolved: more than 1000 seeds would be needed"),
            std::string::npos) << knee.rejected[0];
  // A sweep at a D3 the margin does not cover cannot be judged.
  EXPECT_THROW(find_knee(points, Margin{{{0.12, {0.008, 0.01}}}, "test"}), std::runtime_error);
}

TEST(SweepSummary, TableNamesTheMarginTheKneeAndTheSpeedUp) {
  const fdem::test::TempDir d("sweep_table");
  const auto points = summarize_sweep(read_sweep_csv(write(d / "a.csv", dt_sweep(0.004))), 0.05, 0.15);
  const Knee knee = find_knee(points, kMargin);
  const std::string stays = sweep_markdown({"dt_safety", "0.05", "0.2"}, points, kMargin, &knee);
  EXPECT_NE(stays.find("| 0.12 | 0.2 (default) | 3 of 3 | 0.504 ± 0.021 |"), std::string::npos) << stays;
  EXPECT_NE(stays.find("| +0.0040 [+0.0015, +0.0065] |"), std::string::npos) << stays;
  EXPECT_NE(stays.find("servo oscillation (2 of 3)"), std::string::npos) << stays;
  EXPECT_NE(stays.find("Margin: D3 0.12: ±0.0080 peak, ±0.0100 post-peak q/p; D3 0: ±0.0080 peak, ±0.0100 "
                       "post-peak q/p (test)."),
            std::string::npos) << stays;
  EXPECT_NE(stays.find("**Knee: 0.2** (300 s per unit strain over the D3 values; the reference costs 4.0× that)"),
            std::string::npos)
      << stays;
  EXPECT_NE(stays.find("**Default: 0.2 stays** (it is the knee)."), std::string::npos) << stays;
  const std::string moves = sweep_markdown({"dt_safety", "0.05", "0.1"}, points, kMargin, &knee);
  EXPECT_NE(moves.find("**Default: 0.1 → 0.2** (the knee is cheaper and shown equivalent; the shear becomes "
                       "2.00× faster)."),
            std::string::npos)
      << moves;
  const std::string no_knee = sweep_markdown({"dt_safety", "0.05", "0.1"}, points, Margin{}, nullptr);
  EXPECT_EQ(no_knee.find("Knee"), std::string::npos);
  EXPECT_EQ(no_knee.find("Margin"), std::string::npos);
  // A knee only 1.1× cheaper than the default buys nothing the machine's drift could not.
  double cost_01 = 0;
  for (const auto& p : points)
    if (same_value(p.value, 0.1)) cost_01 += p.cost_per_strain;
  Knee slight = knee;
  slight.cost = cost_01 / 1.1;
  const DefaultDecision slight_decision = decide_default(points, kMargin, slight, 0.1);
  EXPECT_FALSE(slight_decision.moves);
  EXPECT_NE(slight_decision.reason.find("cheaper by less than 1.2×"), std::string::npos) << slight_decision.reason;
}

TEST(SweepSummary, TheCostIsTheWallTimeOrTheSteps) {
  const fdem::test::TempDir d("sweep_cost");
  // dt_safety 0.3 takes 2/3 of 0.2's steps, but its cases ran on a busier machine and
  // took longer: by wall time 0.2 is the knee, by steps 0.3.
  std::string csv = kHeader;
  for (int seed = 1; seed <= 3; ++seed) {
    const double peak = 0.60 + 0.01 * seed;
    for (const auto& [value, steps, wall, err] :
         {std::tuple{"0.2", 3000, 100.0, 0.0}, std::tuple{"0.3", 2000, 120.0, 0.001 * (seed - 2)}}) {
      std::ostringstream o;
      o << "dt_safety," << value << ",0.12," << seed << ",2000,1," << steps << "," << wall << "," << peak + err
        << ",0.4,0.002,-0.05,0.1,0.3,ok\n";
      csv += o.str();
    }
  }
  const auto cases = read_sweep_csv(write(d / "a.csv", csv));
  const Margin m{{{0.12, {0.008, 0.01}}}, "test"};
  const auto by_wall = summarize_sweep(cases, 0.2, 0.3);
  EXPECT_NEAR(point(by_wall, 0.3, 0.12).cost_per_strain, 400, 1e-9);
  EXPECT_EQ(*find_knee(by_wall, m).value_text, "0.2");
  const auto by_steps = summarize_sweep(cases, 0.2, 0.3, true, CostMeasure::steps);
  EXPECT_NEAR(point(by_steps, 0.3, 0.12).cost_per_strain, 2000 / 0.3, 1e-9);
  const Knee knee = find_knee(by_steps, m);
  EXPECT_EQ(*knee.value_text, "0.3");
  SweepLabels labels{"dt_safety", "0.2", "0.2"};
  labels.cost = CostMeasure::steps;
  const std::string md = sweep_markdown(labels, by_steps, m, &knee);
  EXPECT_NE(md.find("| shear steps per unit strain | status |"), std::string::npos) << md;
  EXPECT_NE(md.find("**Knee: 0.3** (6667 steps per unit strain"), std::string::npos) << md;
  EXPECT_NE(md.find("**Default: 0.2 → 0.3** (the knee is cheaper and shown equivalent; the shear becomes 1.50× "
                    "faster)"),
            std::string::npos) << md;
}

TEST(SweepSummary, OnePairedSeedIsNamedAsSuchNotAsAMeanOutsideTheMargin) {
  const fdem::test::TempDir d("sweep_one_seed");
  std::string csv = kHeader;
  csv += row("dt_safety", "0.05", 0.12, 1, 400, 90, 0.60, 0.40);
  csv += row("dt_safety", "0.2", 0.12, 1, 400, 22.5, 0.601, 0.40);
  const auto points = summarize_sweep(read_sweep_csv(write(d / "a.csv", csv)), 0.05, 0.15);
  const Knee knee = find_knee(points, kMargin);
  const std::string md = sweep_markdown({"dt_safety", "0.05", "0.2"}, points, kMargin, &knee);
  EXPECT_NE(md.find("peak +0.0010 ± nan (not resolved: one paired seed, no interval)"), std::string::npos) << md;
  EXPECT_EQ(md.find("its mean is outside the margin"), std::string::npos) << md;
}

// The verdict is the interval's, never the point estimate's: the rule that let a mean
// inside a tolerance pass whatever its scatter is gone.
TEST(SweepSummary, ErrorVerdictIsByTheIntervalAgainstTheMargin) {
  fdem::study::SampleStats e = fdem::study::sample_stats({0.010, 0.012, 0.011});  // 0.011 ± 0.0025
  EXPECT_EQ(error_verdict(e, 0.02), ErrorVerdict::equivalent);
  EXPECT_EQ(error_verdict(e, 0.012), ErrorVerdict::not_resolved);
  EXPECT_EQ(error_verdict(e, 0.005), ErrorVerdict::beyond);
  e = fdem::study::sample_stats({-0.02, 0.05, 0.003});  // mean 0.011 inside ±0.05, half-width 0.089
  EXPECT_EQ(error_verdict(e, 0.05), ErrorVerdict::not_resolved);
  EXPECT_EQ(error_verdict(fdem::study::sample_stats({0.001}), 0.05), ErrorVerdict::not_resolved);  // one seed
  // More seeds of the same scatter never weaken the verdict: equivalent stays equivalent.
  std::vector<double> v{0.010, 0.012, 0.011};
  for (int k = 0; k < 20; ++k) {
    v.push_back(v[k % 3]);
    EXPECT_EQ(error_verdict(fdem::study::sample_stats(v), 0.02), ErrorVerdict::equivalent) << v.size();
  }
}

TEST(SweepSummary, SeedsNeededIsTheFirstCountWhoseIntervalFits) {
  // sd 0.01, mean 0.002, margin 0.0075: room 0.0055; t(n−1) · 0.01/√n < 0.0055 first at
  // n = 16 (t(15) = 2.131: 0.00533) and not at n = 15 (t(14) = 2.145: 0.00554).
  fdem::study::SampleStats e;
  e.n = 4;
  e.mean = 0.002;
  e.sd = 0.01;
  EXPECT_EQ(seeds_needed(e, 0.0075), std::optional<int>(16));
  e.mean = -0.002;
  EXPECT_EQ(seeds_needed(e, 0.0075), std::optional<int>(16));
  // Room 0.0005 for sd 0.01: about 1600 seeds, past the count.
  e.mean = 0.007;
  EXPECT_EQ(seeds_needed(e, 0.0075), std::optional<int>(kMostSeedsCounted + 1));
  e.mean = 0.008;
  EXPECT_FALSE(seeds_needed(e, 0.0075));
  e.n = 1;
  e.mean = 0;
  EXPECT_FALSE(seeds_needed(e, 0.0075));
}

TEST(SweepSummary, DefaultStaysUnlessShownWrongOrBeaten) {
  const fdem::test::TempDir d("sweep_decision");
  // 0.2 errs by 0.006 ± 0.0025: not resolved; the knee 0.1 costs more: 0.2 stays.
  const auto unresolved = summarize_sweep(read_sweep_csv(write(d / "a.csv", dt_sweep(0.006))), 0.05, 0.15);
  auto knee = find_knee(unresolved, kMargin);
  auto decision = decide_default(unresolved, kMargin, knee, 0.2);
  EXPECT_FALSE(decision.moves);
  EXPECT_NE(decision.reason.find("not resolved"), std::string::npos) << decision.reason;
  // 0.2 errs by 0.03 ± 0.0025: beyond: it moves to the knee 0.1 although 0.1 costs more.
  const auto beyond = summarize_sweep(read_sweep_csv(write(d / "b.csv", dt_sweep(0.03))), 0.05, 0.15);
  knee = find_knee(beyond, kMargin);
  decision = decide_default(beyond, kMargin, knee, 0.2);
  EXPECT_TRUE(decision.moves);
  EXPECT_EQ(decision.reason, "an error of the default lies beyond the margin");
  // A default whose seeds failed moves too.
  decision = decide_default(beyond, kMargin, knee, 0.35);
  EXPECT_TRUE(decision.moves);
  EXPECT_EQ(decision.reason, "seeds failed at the default");
}

TEST(SweepSummary, UnpairedSizeSweepComparesSeedMeans) {
  const fdem::test::TempDir d("sweep_unpaired");
  const auto points = summarize_sweep(read_sweep_csv(write(d / "n.csv", size_sweep())), 2000, 0.15, false);
  const auto& p = point(points, 400, 0.12);
  EXPECT_NEAR(p.error.at("peak_qp").mean, 0.56 - 0.61, 1e-12);  // seed means 0.56 and 0.61
  EXPECT_NEAR(p.error.at("peak_qp").se, std::hypot(0.03, 0.01) / std::sqrt(3.0), 1e-12);
}

TEST(SweepSummary, ChartDataSortedByCostAndFailuresListed) {
  const fdem::test::TempDir d("sweep_chart");
  write_chart_data(summarize_sweep(read_sweep_csv(write(d / "a.csv", dt_sweep(0.004))), 0.05, 0.15), d / "c");
  std::ifstream in(d.path / "c" / "d3_0.12.dat");
  std::vector<double> cost;
  std::vector<std::string> label;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    double c, e1, s1, e2, s2;
    std::string l;
    ASSERT_TRUE(ls >> c >> e1 >> s1 >> e2 >> s2 >> l) << line;
    cost.push_back(c);
    label.push_back(l);
  }
  EXPECT_EQ(label, (std::vector<std::string>{"0.35", "0.2", "0.1", "0.05"}));
  EXPECT_TRUE(std::is_sorted(cost.begin(), cost.end()));
  const std::string all = fdem::test::slurp(d.path / "c" / "failed.txt");
  EXPECT_NE(all.find("0.35: servo oscillation (d3 0.12)"), std::string::npos) << all;
}

TEST(SweepSummary, MalformedRowsNameFileLineAndColumn) {
  const fdem::test::TempDir d("sweep_bad");
  std::string s = dt_sweep(0.004);
  s += "dt_safety,0.1,0.12,x,400,1,1000,45,0.6,0.4,0.002,-0.05,0.1,0.3,ok\n";
  const std::string path = write(d / "bad.csv", s);
  try {
    read_sweep_csv(path);
    FAIL() << "accepted a seed 'x'";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":26: column 'seed': 'x' is not a number"), std::string::npos)
        << e.what();
  }
  const std::string other = write(d / "other.csv", dt_sweep(0.004) + row("skin", "1e-3", 0.12, 1, 400, 1, 0.6, 0.4));
  EXPECT_THROW(read_sweep_csv(other), std::runtime_error);
  EXPECT_THROW(read_sweep_csv(write(d / "nocol.csv", "knob,value\ndt_safety,0.1\n")), std::runtime_error);
}
