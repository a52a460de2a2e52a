// The ensemble figures say what they show: every mean figure's key names its bands (± 1
// standard error over n seeds; they were unexplained), its caption too, and Fig. 7 gets the
// bounded blocking moment as a second panel, with the cause of the unbounded one's spikes
// in its caption, when every curve has the column m_b_bounded.
#include "postproc/study/case_groups.h"
#include "postproc/study/gnuplot_figures.h"

#include "temp_dir.h"  // tests/core
#include "test_study_synthetic.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace fdem::study;
namespace fs = std::filesystem;

namespace {

std::vector<StudyCase> ensemble(bool with_bounded) {
  auto cases = synthetic::ensemble_study(synthetic::Law{}, 4);
  if (with_bounded)
    for (auto& c : cases) {
      std::vector<double> b = c.shear.col("m_b");
      for (double& v : b) v *= 0.9;
      c.shear.names.push_back("m_b_bounded");
      c.shear.values.push_back(b);
    }
  return cases;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(StudyFigures, EveryEnsembleBandIsNamedWithItsSeedCount) {
  const fdem::test::TempDir tmp("figures_bands");
  const fs::path dir = tmp.path;
  const auto cases = ensemble(true);
  int mean_figures = 0;
  for (const FigureSpec& f : ensemble_figures(group_cases(cases), dir.string())) {
    if (!has(f.extra, "band=1")) continue;
    ++mean_figures;
    EXPECT_TRUE(has(f.extra, "band_note='± 1 SE (4 seeds)'")) << f.script << ": " << f.extra;
    EXPECT_TRUE(has(f.caption, "± one standard error")) << f.caption;
    EXPECT_TRUE(has(f.caption, "(4 seeds)")) << f.caption;
  }
  EXPECT_EQ(mean_figures, 4);  // Figs. 3, 4, 7, 8 (Fig. 5 draws one mean curve, no band)
}

TEST(StudyFigures, BlockingMomentHasTheBoundedPanelAndExplainsItsSpikes) {
  const fdem::test::TempDir tmp("figures_fig7");
  const fs::path dir = tmp.path;
  for (bool bounded : {true, false}) {
    const auto cases = ensemble(bounded);
    int fig7 = 0;
    for (const FigureSpec& f : ensemble_figures(group_cases(cases), dir.string())) {
      if (f.script != "fig7_blocking_moment.gp") continue;
      ++fig7;
      EXPECT_EQ(has(f.extra, "bounded=1"), bounded) << f.extra;
      EXPECT_EQ(has(f.caption, "spike"), bounded) << f.caption;
    }
    EXPECT_EQ(fig7, 2);  // mean and seeds
    const auto one = synthetic::default_study(synthetic::Law{});
    for (const FigureSpec& f : study_figures(one, dir.string()))
      if (f.script == "fig7_blocking_moment.gp") EXPECT_FALSE(has(f.extra, "bounded=1"));
  }
}
