// The critical state line of a case-list study (postproc/study/critical_state_line.h) on
// cases whose critical void ratio follows a known line in ln p.
#include "postproc/study/critical_state_line.h"
#include "postproc/study/group_report.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "temp_dir.h"  // tests/core

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace fdem::study;
namespace fs = std::filesystem;

namespace {

constexpr double kLambda = 0.02, kE1 = 0.25, kM = 0.31;

// A curve that is steady from ε_a = 0.15 to 0.4 at p, q/p = M and ε_v = 0, with the solid
// fraction that gives e = e_1MPa − λ ln(p/1 MPa) + offset there.
StudyCase steady_case(const std::string& name, int seed, double p, double offset) {
  StudyCase c;
  c.name = name;
  c.seed = seed;
  c.done = true;
  c.shear.names = {"eps_a", "eps_v", "q_over_p", "p"};
  c.shear.values.assign(4, {});
  for (int i = 0; i <= 400; ++i) {
    const double e = 0.001 * i;
    c.shear.values[0].push_back(e);
    c.shear.values[1].push_back(e < 0.15 ? 0.01 * std::sin(10 * e) : 0.0);
    c.shear.values[2].push_back(e < 0.15 ? 0.5 * e : kM);
    c.shear.values[3].push_back(p);
  }
  const double void_ratio = kE1 - kLambda * std::log(p / 1e6) + offset;
  c.metrics.solid_fraction_initial = 1 / (1 + void_ratio);
  return c;
}

CaseTemplate entry(const std::string& name, const std::string& d3, std::vector<std::pair<std::string, std::string>> vars) {
  return CaseTemplate{name, d3, {"--d2", "0.1"}, std::move(vars), "main", "", "1", {}};
}

struct Study {
  StudySpec spec;
  std::vector<StudyCase> cases;
};

Study three_pressures() {
  Study s;
  s.spec.study = "csl";
  s.spec.grains = 10;
  s.spec.seeds = 2;
  s.spec.target_strain = "0.4";
  s.spec.cases = {entry("p0.3", "0.12", {{"pressure", "300000"}}), entry("p1", "0.12", {}),
                  entry("p3", "0.12", {{"pressure", "3000000"}}),
                  entry("undrained", "0.12", {{"loading", "undrained"}}),
                  entry("other_shape", "0", {{"pressure", "300000"}})};
  for (int k = 1; k <= 2; ++k) {
    const double off = k == 1 ? 0.001 : -0.001;
    s.cases.push_back(steady_case(fmt::format("p0.3_s{}", k), k, 3e5, off));
    s.cases.push_back(steady_case(fmt::format("p1_s{}", k), k, 1e6, -off));
    s.cases.push_back(steady_case(fmt::format("p3_s{}", k), k, 3e6, off));
    s.cases.push_back(steady_case(fmt::format("undrained_s{}", k), k, 1e6, 0));
  }
  return s;
}

TEST(CriticalStateLine, TheDrainedEntriesAtSeveralPressuresGiveTheLineAndM) {
  const Study s = three_pressures();
  const auto groups = group_by_entry(s.cases, s.spec);
  const auto series = critical_state_series(s.spec, groups, 4e8);
  ASSERT_EQ(series.size(), 1u);  // the undrained entry and the single-pressure shape are no series
  const auto& line = series.front();
  EXPECT_EQ(line.label, "p0.3, p1, p3");
  ASSERT_EQ(line.points.size(), 6u);
  for (const auto& pt : line.points) EXPECT_TRUE(pt.cs.reached) << pt.c->name;
  EXPECT_NEAR(line.lambda(), kLambda, 2e-3);
  EXPECT_LT(-line.line.high, kLambda);  // the interval holds the true λ
  EXPECT_GT(-line.line.low, kLambda);
  EXPECT_NEAR(line.line.intercept, kE1, 2e-3);
  EXPECT_NEAR(line.m.mean, kM, 1e-9);
  EXPECT_EQ(line.m.n, 6);
}

TEST(CriticalStateLine, AServoGainOfItsOwnKeepsAPressureOnTheLine) {
  Study s = three_pressures();
  s.spec.cases[0].vars.emplace_back("servo_gain_shear", "24");
  const auto series = critical_state_series(s.spec, group_by_entry(s.cases, s.spec), 4e8);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series.front().label, "p0.3, p1, p3");
  EXPECT_EQ(series.front().points.size(), 6u);
  Study other = three_pressures();  // a physical setting still splits the series
  other.spec.cases[0].vars.emplace_back("mu_shear", "0.3");
  const auto split = critical_state_series(other.spec, group_by_entry(other.cases, other.spec), 4e8);
  ASSERT_EQ(split.size(), 1u);
  EXPECT_EQ(split.front().label, "p1, p3");
}

TEST(CriticalStateLine, CasesReachedAtOnePressureGiveMButNoLine) {
  Study s = three_pressures();
  for (auto& c : s.cases)  // dilating to the end at 0.3 and 3 MPa: not reached
    if (c.name.rfind("p1_", 0) != 0)
      for (std::size_t k = 0; k < c.shear.values[0].size(); ++k) c.shear.values[1][k] = -0.2 * c.shear.values[0][k];
  const auto groups = group_by_entry(s.cases, s.spec);
  CriticalStateCriteria criteria;
  const auto series = critical_state_series(s.spec, groups, 4e8, criteria);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].m.n, 2);
  EXPECT_EQ(series[0].line.n, 0);
  EXPECT_FALSE(std::isfinite(series[0].lambda()));
  EXPECT_NE(critical_state_markdown(series, criteria).find("share one pressure"), std::string::npos);
}

TEST(CriticalStateLine, TheSectionNamesTheCriteriaAndWarnsForSoftGrains) {
  const Study s = three_pressures();
  const auto groups = group_by_entry(s.cases, s.spec);
  CriticalStateCriteria criteria;
  const std::string md = critical_state_markdown(critical_state_series(s.spec, groups, 4e8, criteria), criteria);
  EXPECT_NE(md.find("over the last Δε_a = 0.2 of its curve"), std::string::npos) << md;
  EXPECT_NE(md.find("|dε_v/dε_a| < 0.05 and |d(q/p)/dε_a| < 0.2"), std::string::npos) << md;
  EXPECT_NE(md.find("**p0.3, p1, p3**: M = 0.31"), std::string::npos) << md;
  // No packing folders here: κ unknown, no warning.
  EXPECT_EQ(md.find("Warning"), std::string::npos);
  // With its packing (13 mm grains, 1 m thick) and soft contacts, the 1 and 3 MPa cases are soft, e.g. at 3 MPa
  // κ = 1e7 / (3e6 · 0.013 · 1) = 256.
  const fdem::test::TempDir tmp("csl");
  const fs::path dir = tmp.path;
  fs::create_directories(dir / "packing");
  std::ofstream(dir / "packing" / "packing.json")
      << R"({"generator": {"radius_min": 0.006, "radius_max": 0.007}, "thickness": 1.0})";
  Study soft = three_pressures();
  for (auto& c : soft.cases) c.dir = dir.string();
  const auto soft_groups = group_by_entry(soft.cases, soft.spec);
  const auto soft_series = critical_state_series(soft.spec, soft_groups, 1e7, criteria);
  EXPECT_NEAR(soft_series.front().points[4].stiffness_number, 1e7 / (3e6 * 0.013), 1e-6);
  const std::string soft_md = critical_state_markdown(soft_series, criteria);
  EXPECT_NE(soft_md.find("**Warning:** κ below the rigid-grain regime in p1_s1, p1_s2, p3_s1, p3_s2:"), std::string::npos) << soft_md;
  // A window longer than the steady part: not reached.
  criteria.window = 0.3;
  const auto strict = critical_state_series(s.spec, groups, 4e8, criteria);
  EXPECT_FALSE(strict.front().points.front().cs.reached);
  EXPECT_EQ(strict.front().m.n, 0);
}

}  // namespace
