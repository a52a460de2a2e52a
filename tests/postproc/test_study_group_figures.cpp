// The figures of a case-list study beyond the ensemble curves (postproc/study/
// group_figures.h): which cases each draws, and that gnuplot draws them.
#include "postproc/study/group_figures.h"
#include "postproc/study/group_report.h"

#include "temp_dir.h"    // tests/core
#include "test_files.h"  // tests/core
#include "test_study_synthetic.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace fdem::study;
namespace fs = std::filesystem;

namespace {

struct GroupFigures : ::testing::Test {
  fdem::test::TempDir tmp{"group_figures"};
  fs::path dir = tmp.path;
  StudySpec spec;
  std::vector<StudyCase> cases;
  void SetUp() override {
    spec.study = "paths";
    spec.grains = 4;
    spec.seeds = 2;
    spec.target_strain = "0.3";
    const auto entry = [](const char* name, std::vector<std::pair<std::string, std::string>> vars) {
      return CaseTemplate{name, "0.12", {}, std::move(vars), "main", "", "1", {}};
    };
    spec.cases = {entry("low", {{"pressure", "300000"}}), entry("high", {{"pressure", "3000000"}}),
                  entry("undrained", {{"loading", "undrained"}}), entry("cyclic", {{"loading", "cyclic"}})};
    synthetic::Law law;
    law.random_noise = true;
    for (const auto& t : spec.cases)
      for (int k = 1; k <= 2; ++k) {
        StudyCase c = synthetic::make_case(law, fmt::format("{}_s{}", t.name, k), 0.12, k);
        c.dir = (dir / "study" / c.name).string();
        synthetic::write_case_folder((dir / "study").string(), c);
        cases.push_back(std::move(c));
      }
  }
};

TEST_F(GroupFigures, StressPathsDrawTheUndrainedAndCyclicSeedsAndTheLoopsTheFirstCyclicSeed) {
  const auto groups = group_by_entry(cases, spec);
  const auto figs = loading_path_figures(spec, groups, (dir / "figures").string());
  ASSERT_EQ(figs.size(), 2u);
  EXPECT_EQ(figs[0].script, "stress_path.gp");
  EXPECT_EQ(figs[0].csvs.size(), 4u);  // undrained and cyclic, two seeds each
  EXPECT_EQ(figs[0].titles, (std::vector<std::string>{"undrained", "-", "cyclic", "-"}));
  EXPECT_EQ(figs[1].script, "cyclic_loops.gp");
  EXPECT_EQ(figs[1].csvs, (std::vector<std::string>{(dir / "study" / "cyclic_s1" / "run" / "shear.csv").string()}));
  for (const auto& f : figs) {
    render_figure(f, FDEM_FIGURE_SCRIPTS_DIR);
    EXPECT_GT(fs::file_size(f.png), 1000u) << f.png;
  }
}

TEST_F(GroupFigures, TheCriticalStateLineHasAPointPerCaseOfItsSeries) {
  const auto groups = group_by_entry(cases, spec);
  CriticalStateCriteria loose;  // the synthetic curves still soften a little at 0.3
  loose.max_stress_ratio_rate = 1;
  loose.max_dilatancy = 5;  // and dilate: eps_v = a eps_a - b eps_a^2
  const auto series = critical_state_series(spec, groups, 4e8, loose);
  ASSERT_EQ(series.size(), 1u);  // low and high; the undrained and cyclic entries are not drained
  EXPECT_EQ(series[0].label, "low, high");
  const auto figs = critical_state_figures(series, (dir / "figures").string(), (dir / "data").string());
  ASSERT_EQ(figs.size(), 1u);
  EXPECT_EQ(figs[0].csvs[0], (dir / "data" / "critical_state_1.csv").string());
  const std::string csv = fdem::test::slurp(figs[0].csvs[0]);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header + 4 cases
  EXPECT_NE(csv.find(",1\n"), std::string::npos) << csv;
  EXPECT_NE(figs[0].extra.find("lambdas='"), std::string::npos);
  render_figure(figs[0], FDEM_FIGURE_SCRIPTS_DIR);
  EXPECT_GT(fs::file_size(figs[0].png), 1000u);
}

}  // namespace

namespace {

TEST_F(GroupFigures, SeriesOfCurvesShorterThanTheWindowMakeNoFigure) {
  const auto groups = group_by_entry(cases, spec);
  CriticalStateCriteria long_window;
  long_window.window = 0.5;  // the curves end at 0.3
  const auto series = critical_state_series(spec, groups, 4e8, long_window);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_TRUE(critical_state_figures(series, (dir / "figures").string(), (dir / "data").string()).empty());
}

}  // namespace
