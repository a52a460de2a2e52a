// The speed-accuracy sweep's reduction (postproc/sweep) on synthetic KNOB.csv files whose
// answers are known: paired errors, failures, the tolerance from a size sweep, the knee,
// the table and the chart data.
#include "postproc/sweep/sweep_report.h"
#include "temp_dir.h"  // tests/core

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace fdem::sweep;

namespace {

const char* kHeader =
    "knob,value,d3,seed,n_grains,ranks,steps,wall_s,peak_qp,post_peak_qp,max_contraction,final_eps_v,mb_plateau,"
    "peak_ac,status\n";


std::string write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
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

// 2000-grain samples: peak sd 0.01, post-peak sd 0.02 for both D3 → tolerance 0.005, 0.01.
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

TEST(SweepSummary, ToleranceIsHalfTheScatterOfTheStudySize) {
  const fdem::test::TempDir d("sweep_tolerance");
  const auto tol = tolerance_from_size_sweep(read_sweep_csv(write(d / "n.csv", size_sweep())), 2000);
  ASSERT_EQ(tol.size(), 2u);
  EXPECT_NEAR(tol.at(0.12).peak, 0.005, 1e-12);
  EXPECT_NEAR(tol.at(0.12).post_peak, 0.01, 1e-12);
  EXPECT_TRUE(tolerance_from_size_sweep(read_sweep_csv(d / "n.csv"), 8000).empty());
  // Two seeds are not enough to take an sd from (it can be anything from 0 up).
  const std::string two = std::string(kHeader) + row("n_grains", "2000", 0.12, 1, 2000, 400, 0.60, 0.40) +
                          row("n_grains", "2000", 0.12, 2, 2000, 400, 0.61, 0.40);
  EXPECT_TRUE(tolerance_from_size_sweep(read_sweep_csv(write(d / "two.csv", two)), 2000).empty());
  // Cases of several sweeps at the study's size pool: two seeds here and a third run
  // elsewhere make an sd, named by where they came from.
  auto pooled = read_sweep_csv(d / "two.csv");
  const std::string other = std::string(kHeader) + row("integrator", "3", 0.12, 1, 2000, 400, 0.64, 0.46);
  const auto more = read_sweep_csv(write(d / "other.csv", other));
  pooled.insert(pooled.end(), more.begin(), more.end());
  const auto from_both = tolerance_from_size_sweep(pooled, 2000, "two.csv, other.csv");
  ASSERT_EQ(from_both.count(0.12), 1u);
  EXPECT_NEAR(from_both.at(0.12).post_peak, 0.5 * std::sqrt(0.0012), 1e-12);  // sd of 0.40, 0.40, 0.46
  EXPECT_NE(from_both.at(0.12).source.find("3 runs of 2000 grains (two.csv, other.csv)"), std::string::npos)
      << from_both.at(0.12).source;
  // Pooled over the values whose seeds all finished (0.05, 0.1: sd 0.02; 0.2: sd 0.021),
  // 400-grain samples → scaled by sqrt(400/2000), halved; 0.35 (failures) left out.
  const auto points = summarize_sweep(read_sweep_csv(write(d / "dt.csv", dt_sweep(0.004))), 0.05, 0.15);
  const auto t = tolerance_from_pooled_scatter(points, 0.12, 400, 2000);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->peak, 0.5 * std::sqrt((0.02 * 0.02 * 2 * 2 + 0.021 * 0.021 * 2) / 6) * std::sqrt(0.2), 1e-12);
  EXPECT_NE(t->source.find("pooled over 3 values (6 degrees of freedom)"), std::string::npos) << t->source;
  EXPECT_FALSE(tolerance_from_pooled_scatter(points, 0.5, 400, 2000));  // no such D3
}

TEST(SweepSummary, KneeIsTheCheapestValueWithinTolerance) {
  const fdem::test::TempDir d("sweep_knee");
  const auto tol = tolerance_from_size_sweep(read_sweep_csv(write(d / "n.csv", size_sweep())), 2000);
  // 0.2 errs by 0.004 < 0.005: the knee, and 0.35 (cheaper) has failures.
  auto knee = find_knee(summarize_sweep(read_sweep_csv(write(d / "a.csv", dt_sweep(0.004))), 0.05, 0.15), tol);
  ASSERT_TRUE(knee.value_text);
  EXPECT_EQ(*knee.value_text, "0.2");
  EXPECT_NEAR(knee.cost, 300, 1e-9);  // 150 per D3
  ASSERT_EQ(knee.rejected.size(), 1u);
  EXPECT_NE(knee.rejected[0].find("0.35: 2 of 3 seeds failed"), std::string::npos) << knee.rejected[0];
  // 0.2 errs by 0.006 > 0.005: the knee moves to 0.1.
  knee = find_knee(summarize_sweep(read_sweep_csv(write(d / "b.csv", dt_sweep(0.006))), 0.05, 0.15), tol);
  ASSERT_TRUE(knee.value_text);
  EXPECT_EQ(*knee.value_text, "0.1");
  ASSERT_EQ(knee.rejected.size(), 2u);
  // +0.006 ± 0.0025 (95 % half-width, 3 seeds) against ±0.005: outside, but not surely.
  EXPECT_NE(knee.rejected[0].find("0.2: D3 = 0.12: error +0.0060 peak (not resolved)"), std::string::npos)
      << knee.rejected[0];
  // Without a tolerance for D3 = 0 no value qualifies, the reference included.
  knee = find_knee(summarize_sweep(read_sweep_csv(d / "a.csv"), 0.05, 0.15), {{0.12, tol.at(0.12)}});
  EXPECT_FALSE(knee.value_text);
}

TEST(SweepSummary, TableNamesTheKneeAndTheSpeedUp) {
  const fdem::test::TempDir d("sweep_table");
  const auto tol = tolerance_from_size_sweep(read_sweep_csv(write(d / "n.csv", size_sweep())), 2000);
  const auto points = summarize_sweep(read_sweep_csv(write(d / "a.csv", dt_sweep(0.004))), 0.05, 0.15);
  const Knee knee = find_knee(points, tol);
  const std::string stays = sweep_markdown({"dt_safety", "0.05", "0.2"}, points, tol, &knee);
  EXPECT_NE(stays.find("| 0.12 | 0.2 (default) | 3 of 3 | 0.504 ± 0.021 |"), std::string::npos) << stays;
  EXPECT_NE(stays.find("| +0.0040 ± 0.0006 |"), std::string::npos) << stays;
  EXPECT_NE(stays.find("servo oscillation (2 of 3)"), std::string::npos) << stays;
  EXPECT_NE(stays.find("**Knee: 0.2** (300 s per unit strain over the D3 values; the reference costs 4.0× that)"),
            std::string::npos)
      << stays;
  EXPECT_NE(stays.find("**Default: 0.2 stays** (it is the knee)."), std::string::npos) << stays;
  const std::string moves = sweep_markdown({"dt_safety", "0.05", "0.1"}, points, tol, &knee);
  EXPECT_NE(moves.find("**Default: 0.1 → 0.2** (the knee is cheaper and within the tolerance; the shear becomes "
                       "2.00× faster)."),
            std::string::npos)
      << moves;
  EXPECT_EQ(sweep_markdown({"dt_safety", "0.05", "0.1"}, points, tol, nullptr).find("Knee"), std::string::npos);
  // A knee only 1.1× cheaper than the default buys nothing the machine's drift could not.
  double cost_01 = 0;
  for (const auto& p : points)
    if (same_value(p.value, 0.1)) cost_01 += p.cost_per_strain;
  Knee slight = knee;
  slight.cost = cost_01 / 1.1;
  const DefaultDecision slight_decision = decide_default(points, tol, slight, 0.1);
  EXPECT_FALSE(slight_decision.moves);
  EXPECT_NE(slight_decision.reason.find("cheaper by less than 1.2×"), std::string::npos) << slight_decision.reason;
}

TEST(SweepSummary, ErrorVerdictTellsEffectFromScatter) {
  fdem::study::SampleStats e = fdem::study::sample_stats({0.010, 0.012, 0.011});  // mean 0.011, tight
  EXPECT_EQ(error_verdict(e, 0.02), ErrorVerdict::within);
  EXPECT_EQ(error_verdict(e, 0.005), ErrorVerdict::beyond);  // 0.011 ± 0.0025 is outside ±0.005
  e = fdem::study::sample_stats({-0.02, 0.05, 0.003});       // mean 0.011, scattered
  EXPECT_EQ(error_verdict(e, 0.005), ErrorVerdict::not_resolved);
}

TEST(SweepSummary, DefaultStaysUnlessShownWrongOrBeaten) {
  const fdem::test::TempDir d("sweep_decision");
  const auto tol = tolerance_from_size_sweep(read_sweep_csv(write(d / "n.csv", size_sweep())), 2000);
  // 0.2 errs by 0.006 ± 0.0025: not resolved; the knee 0.1 costs more: 0.2 stays.
  const auto unresolved = summarize_sweep(read_sweep_csv(write(d / "a.csv", dt_sweep(0.006))), 0.05, 0.15);
  auto knee = find_knee(unresolved, tol);
  auto decision = decide_default(unresolved, tol, knee, 0.2);
  EXPECT_FALSE(decision.moves);
  EXPECT_NE(decision.reason.find("not resolved"), std::string::npos) << decision.reason;
  // 0.2 errs by 0.03 ± 0.0025: beyond: it moves to the knee 0.1 although 0.1 costs more.
  const auto beyond = summarize_sweep(read_sweep_csv(write(d / "b.csv", dt_sweep(0.03))), 0.05, 0.15);
  knee = find_knee(beyond, tol);
  decision = decide_default(beyond, tol, knee, 0.2);
  EXPECT_TRUE(decision.moves);
  EXPECT_EQ(decision.reason, "an error of the default lies beyond the tolerance");
  // A default whose seeds failed moves too.
  decision = decide_default(beyond, tol, knee, 0.35);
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
  std::ifstream f(d.path / "c" / "failed.txt");
  std::string all((std::istreambuf_iterator<char>(f)), {});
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
