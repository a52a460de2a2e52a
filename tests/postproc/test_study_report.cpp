// Reading a study folder and the fdem_study_report executable end to end, on a
// synthetic study written into a temporary folder.
#include "core/csv_table.h"
#include "postproc/study/csv_columns.h"
#include "postproc/study/gnuplot_figures.h"
#include "postproc/study/machine_info.h"
#include "postproc/study/study_case.h"
#include "postproc/study/study_markdown.h"
#include "postproc/study/summary_table.h"

#include "temp_dir.h"    // tests/core
#include "test_files.h"  // tests/core
#include "test_study_synthetic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace fdem::study;
using fdem::test::slurp;

namespace {

fs::path write_default_study(const fs::path& root) {
  const fs::path study = root / "study";
  for (const auto& c : synthetic::default_study(synthetic::Law{}))
    synthetic::write_case_folder(study.string(), c);
  return study;
}

}  // namespace

// The integrator of each case is read from case.json and shown; a D3 whose cases ran with
// different integrators is named, with its cases, so that a mixed ensemble is never hidden.
TEST(StudyReport, CasesShowTheirIntegratorAndMixedOnesAreNamed) {
  const fdem::test::TempDir tmp("integrators");
  const fs::path d = tmp.path;
  auto cases = synthetic::default_study(synthetic::Law{});
  for (auto& c : cases) c.integrator = c.d3 == 0 ? "spheres" : "rigid2d";
  for (auto& c : cases)
    if (c.name == "d3_0.12_seed2") c.integrator = "multisphere";
  for (const auto& c : cases) synthetic::write_case_folder((d / "study").string(), c);
  StudyReportInput in;
  in.study_dir = (d / "study").string();
  in.cases = load_study(in.study_dir);
  ASSERT_EQ(in.cases.size(), cases.size());
  for (const auto& c : in.cases) EXPECT_FALSE(c.integrator.empty()) << c.name;
  const std::string md = study_markdown(in);
  EXPECT_NE(md.find("| d3_0.12_seed2 | scatter | 0.12 | 2 | 4 | 2 | multisphere |"), std::string::npos) << md;
  EXPECT_NE(md.find("- D3 = 0.12: the cases ran with different integrators of the grains: multisphere "
                    "(d3_0.12_seed2); rigid2d (d3_0.12"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("- D3 = 0: the cases ran with different"), std::string::npos) << md;
}

TEST(StudyCsv, ColumnsByNameAndErrorsNameTheLine) {
  const fdem::test::TempDir tmp("csv");
  const fs::path d = tmp.path;
  std::ofstream(d / "a.csv") << "step,eps_a,q\n0,0,1\n1,0.1,\n2,0.2,nan\n";
  const auto t = read_csv_columns((d / "a.csv").string());
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_DOUBLE_EQ(t.col("eps_a")[2], 0.2);
  EXPECT_TRUE(std::isnan(t.col("q")[1]));
  EXPECT_THROW(t.col("p"), std::runtime_error);

  std::ofstream(d / "bad.csv") << "step,eps_a\n0,0\n1,x0.1\n";
  try {
    read_csv_columns((d / "bad.csv").string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x0.1"), std::string::npos) << e.what();
  }
}

TEST(StudyCsv, IncompleteLastLineOfARunningCaseIsDropped) {
  const fdem::test::TempDir tmp("csv_partial");
  const fs::path d = tmp.path;
  std::ofstream(d / "a.csv") << "step,eps_a,q\n0,0,1\n1,0.1,2\n2,0.2";
  EXPECT_EQ(read_csv_columns((d / "a.csv").string()).rows(), 2u);
}

TEST(StudyFolder, LoadsCasesWithRolesTimingsAndSolidFraction) {
  const fdem::test::TempDir tmp("load");
  const fs::path root = tmp.path;
  const auto cases = load_study(write_default_study(root).string());
  ASSERT_EQ(cases.size(), 7u);
  EXPECT_EQ(cases.front().name, "d3_0.00");  // main series first, by D3
  EXPECT_EQ(cases[5].role, CaseRole::scatter);
  EXPECT_EQ(cases[6].role, CaseRole::rate);
  EXPECT_EQ(cases[6].reference, "d3_0.12");
  EXPECT_TRUE(cases[0].done);
  EXPECT_DOUBLE_EQ(cases[0].stages.at("shear").wall_s, 100.0);
  EXPECT_EQ(cases[0].stages.at("consolidate").steps, 20000);
  EXPECT_NEAR(cases[0].metrics.solid_fraction_initial, 4 * 0.0425 / (0.25 * 0.8), 1e-12);
}

// The study's elapsed time: first attempt (less the pack time) to the last DONE, over the
// cases that have both stamps; a case without them (DONE "done", no attempts.log) is left
// out, and so is the elapsed line when no case has them.
TEST(StudyFolder, ElapsedTimeRunsFromTheFirstStartToTheLastFinish) {
  const fdem::test::TempDir tmp("elapsed");
  const fs::path root = tmp.path;
  const fs::path study = write_default_study(root);
  EXPECT_EQ(timing_table(load_study(study.string())).find("Elapsed"), std::string::npos);
  // d3_0.00 from 10:00:00 (attempt at 10:00:01.5, after 1.5 s of packing) to 10:30;
  // d3_0.12 from 10:10 to 11:00 (the last); the others keep no stamps.
  std::ofstream(study / "d3_0.00" / "attempts.log") << "2026-12-18T10:00:01Z attempt 1 \n";
  std::ofstream(study / "d3_0.00" / "DONE") << "2026-12-18T10:30:00Z\n";
  std::ofstream(study / "d3_0.12" / "attempts.log")
      << "2026-12-18T10:10:01Z attempt 1 \n2026-12-18T10:20:00Z attempt 2 -var resume x\n";
  std::ofstream(study / "d3_0.12" / "DONE") << "2026-12-18T11:00:00Z\n";
  std::ofstream(study / "d3_0.02" / "attempts.log") << "garbage\n";
  const auto cases = load_study(study.string());
  const auto& c = cases.front();
  ASSERT_EQ(c.name, "d3_0.00");
  ASSERT_TRUE(c.started_s && c.finished_s);
  EXPECT_DOUBLE_EQ(*c.finished_s - *c.started_s, 1800 - 1 + 1.5);
  EXPECT_FALSE(cases[1].started_s);  // d3_0.02: no stamp in its attempts.log
  EXPECT_FALSE(cases[1].finished_s);
  const std::string t = timing_table(cases);
  // 10:00:01 − 1.5 s to 11:00:00: 3600.5 s; the two cases' own times add up to 2 × 111.5 s.
  EXPECT_NE(t.find("**3600 s = 1.00 h** for the 2 of 7 cases with both time stamps, whose own "
                   "wall times add up to 223 s (0.06 cases at a time"),
            std::string::npos)
      << t;
}

TEST(StudyFolder, MalformedCaseJsonNamesTheFile) {
  const fdem::test::TempDir tmp("badjson");
  const fs::path root = tmp.path;
  const fs::path study = write_default_study(root);
  std::ofstream(study / "d3_0.06" / "case.json") << "{\"name\": \"d3_0.06\"";
  try {
    load_study(study.string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("d3_0.06/case.json"), std::string::npos) << e.what();
  }
}

TEST(StudySummary, OneRowPerCaseWithEveryMetric) {
  const auto csv = summary_csv(synthetic::default_study(synthetic::Law{}));
  fdem::CsvLineCursor lines(csv);
  ASSERT_TRUE(lines.next());
  const auto header = fdem::split_csv_fields(lines.line);
  int rows = 0;
  while (lines.next()) ++rows;
  EXPECT_EQ(rows, 7);
  for (const auto& m : metric_columns())
    EXPECT_NE(std::find(header.begin(), header.end(), m.name), header.end()) << m.name;
}

TEST(StudyMachine, CpuinfoIsSummarised) {
  EXPECT_EQ(describe_cpuinfo("processor\t: 0\nmodel name\t: Test CPU 9000\n\n"
                             "processor\t: 1\nmodel name\t: Test CPU 9000\n"),
            "Test CPU 9000 (2 logical CPUs)");
  EXPECT_EQ(describe_cpuinfo(""), "unknown CPU");
  EXPECT_NE(describe_this_machine().find("nproc = "), std::string::npos);
}

TEST(StudyFigures, GnuplotWordListsRejectSpaces) {
  FigureSpec f{"fig3_stress_volume.gp", "x.png", "", {"a b/shear.csv"}, {"D_3=0"}};
  EXPECT_THROW(gnuplot_expression(f, "/s"), std::runtime_error);
  f.csvs = {"a/shear.csv", "b/shear.csv"};
  EXPECT_THROW(gnuplot_expression(f, "/s"), std::runtime_error);  // 2 vs 1 title
  f.titles = {"D_3=0", "D_3=0.12"};
  EXPECT_EQ(gnuplot_expression(f, "/s"),
            "figdir='/s'; cases='a/shear.csv b/shear.csv'; titles='D_3=0 D_3=0.12'");
}

#ifdef FDEM_STUDY_REPORT_EXE
// fdem_study_report on `study` into `docs` (study.md, figures/, study_summary.csv, log.txt).
int run_report(const fs::path& study, const fs::path& docs, const std::string& extra = "") {
  fs::create_directories(docs);
  const std::string cmd =
      fmt::format("'{}' '{}' --markdown '{}' --figures '{}' --summary '{}' {} > '{}' 2>&1",
                  FDEM_STUDY_REPORT_EXE, study.string(), (docs / "study.md").string(),
                  (docs / "figures").string(), (docs / "study_summary.csv").string(), extra,
                  (docs / "log.txt").string());
  return std::system(cmd.c_str());
}

// --rerun: the claims of a second run of the study beside this one's. The re-run here has
// no shape effect on peak q/p (peak_slope 0): claim 1 must change and be marked.
TEST(StudyReportExe, RerunSetsTheOtherRunsVerdictsBesideAndMarksTheChangedOnes) {
  const fdem::test::TempDir tmp("report_rerun");
  const fs::path root = tmp.path;
  synthetic::Law law;
  law.seed_noise = 0.02;
  for (const auto& c : synthetic::ensemble_study(law, 4))
    synthetic::write_case_folder((root / "study").string(), c);
  synthetic::Law flat = law;
  flat.peak_slope = 0;
  for (const auto& c : synthetic::ensemble_study(flat, 4))
    synthetic::write_case_folder((root / "rerun").string(), c);
  const fs::path docs = root / "docs";
  ASSERT_EQ(run_report(root / "study", docs, fmt::format("--no-figures --rerun '{}'",
                                                          (root / "rerun").string())),
            0)
      << slurp(docs / "log.txt");
  const std::string md = slurp(docs / "study.md");
  const auto at = md.find("## The verdicts on a re-run");
  ASSERT_NE(at, std::string::npos) << md;
  const std::string section = md.substr(at, md.find("## Per-group", at) - at);
  // Same names, seeds and rates: 24 shared cases, the 4 disc cases (peak_slope · D3 = 0)
  // with the very same curve.
  EXPECT_NE(section.find("(24 cases). Of the 24 finished cases the two runs share (same D3, "
                         "seed and rate), 4 have the very same shear curve"),
            std::string::npos) << section;
  EXPECT_NE(section.find("the other 20 are"), std::string::npos) << section;
  EXPECT_NE(section.find("| 1. higher D3 gives a higher peak q/p | holds | not resolved at this "
                         "ensemble size | **no** |"),
            std::string::npos)
      << section;
  EXPECT_NE(section.find("| 9. higher D3 gives a lower rotation mobility | holds | holds | yes |"),
            std::string::npos) << section;
  EXPECT_NE(section.find("7 of 9 verdicts are the same in both runs."), std::string::npos) << section;
  // Without --rerun there is no such section; a rerun folder that does not exist is refused.
  ASSERT_EQ(run_report(root / "study", docs, "--no-figures"), 0);
  EXPECT_EQ(slurp(docs / "study.md").find("## The verdicts on a re-run"), std::string::npos);
  EXPECT_NE(run_report(root / "study", docs, "--no-figures --rerun /nonexistent/study"), 0);
}

TEST(StudyReportExe, WritesMarkdownSummaryAndFiguresDeterministically) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const fdem::test::TempDir tmp("report");
  const fs::path root = tmp.path;
  const fs::path study = write_default_study(root);
  const auto run = [&](const fs::path& docs) { return run_report(study, docs); };
  ASSERT_EQ(run(root / "docs"), 0) << slurp(root / "docs" / "log.txt");
  const std::string md = slurp(root / "docs" / "study.md");
  for (int n = 1; n <= 9; ++n) EXPECT_NE(md.find(fmt::format("\n{}. **", n)), std::string::npos) << n << "\n" << md;
  EXPECT_NE(md.find("](figures/fig3_stress_volume.png)"), std::string::npos);
  EXPECT_NE(md.find("nproc = "), std::string::npos);
  EXPECT_NE(md.find("d3_0.12_slow"), std::string::npos);
  for (const char* png : {"fig3_stress_volume.png", "fig4_anisotropy.png",
                          "fig5_stress_force_fabric.png", "fig7_blocking_moment.png",
                          "fig8_rotation_mobility.png"})
    EXPECT_GT(fs::file_size(root / "docs" / "figures" / png), 5000u) << png;
  // No temporary files left next to the outputs.
  for (const auto& e : fs::directory_iterator(root / "docs" / "figures"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();

  ASSERT_EQ(run(root / "docs2"), 0);
  EXPECT_EQ(md, slurp(root / "docs2" / "study.md"));
  EXPECT_EQ(slurp(root / "docs" / "study_summary.csv"),
            slurp(root / "docs2" / "study_summary.csv"));
}

TEST(StudyReportExe, EnsembleReportHasMeansIntervalsTestsAndBandFigures) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const fdem::test::TempDir tmp("report_ensemble");
  const fs::path root = tmp.path;
  const fs::path study = root / "study";
  synthetic::Law law;
  law.seed_noise = 0.02;
  for (const auto& c : synthetic::ensemble_study(law, 4))
    synthetic::write_case_folder(study.string(), c);
  const fs::path docs = root / "docs";
  ASSERT_EQ(run_report(study, docs), 0) << slurp(docs / "log.txt");
  const std::string md = slurp(docs / "study.md");
  EXPECT_NE(md.find("Ensemble: seeds 1–4 — 20 finished default-rate cases over 5 D3"),
            std::string::npos) << md;
  EXPECT_NE(md.find("Student t-interval"), std::string::npos);
  EXPECT_NE(md.find("| n | 4 | 4 | 4 | 4 | 4 | 4 |"), std::string::npos) << md;
  EXPECT_NE(md.find(" ± "), std::string::npos);
  EXPECT_NE(md.find("1. **holds** — higher D3 gives a higher peak q/p.  \n   Read as: "),
            std::string::npos) << md;
  EXPECT_NE(md.find("   Halves: peak q/p: odd seeds holds"), std::string::npos) << md;
  EXPECT_EQ(md.find("single sample (not resolved"), std::string::npos);
  EXPECT_NE(md.find("slower − default"), std::string::npos);  // paired rate table
  EXPECT_EQ(md.find("## Sample scatter"), std::string::npos);  // the sd replaces it
  for (const char* png : {"fig3_stress_volume.png", "fig3_stress_volume_seeds.png",
                          "fig4_anisotropy.png", "fig4_anisotropy_seeds.png",
                          "fig5_stress_force_fabric.png", "fig7_blocking_moment.png",
                          "fig7_blocking_moment_seeds.png", "fig8_rotation_mobility.png",
                          "fig8_rotation_mobility_seeds.png"}) {
    ASSERT_TRUE(fs::exists(docs / "figures" / png)) << png << "\n" << slurp(docs / "log.txt");
    EXPECT_GT(fs::file_size(docs / "figures" / png), 5000u) << png;
    EXPECT_NE(md.find(fmt::format("](figures/{})", png)), std::string::npos) << png;
  }
  const auto mean = read_csv_columns((docs / "figures" / "ensemble" / "mean_d3_0.12.csv").string());
  EXPECT_TRUE(mean.has("q_over_p_se"));
  EXPECT_EQ(mean.col("n").front(), 4);
  // Summary: the old columns first, then the group statistics.
  const fdem::CsvTextTable summary = fdem::read_csv_text((docs / "study_summary.csv").string());
  const std::string header = fmt::format("{}", fmt::join(summary.header, ","));
  EXPECT_EQ(header.rfind("name,role,d3,seed,n_grains,strain_rate,eps_a_reached,peak_qp,", 0), 0u);
  EXPECT_NE(header.find(",steps_shear,group,group_n,peak_qp_group_mean,peak_qp_group_sd,"
                        "peak_qp_group_ci95,"),
            std::string::npos) << header;
  ASSERT_FALSE(summary.rows.empty());
  EXPECT_EQ(summary.rows[0][summary.column("group")], "d3_0.00");
  EXPECT_EQ(summary.rows[0][summary.column("group_n")], "4");
}

TEST(StudyReportExe, ASingleSeedStudyIsNoEnsembleAndDecidesNoClaim) {
  const fdem::test::TempDir tmp("report_single");
  const fs::path root = tmp.path;
  const fs::path study = write_default_study(root);
  const std::string cmd = fmt::format("'{}' '{}' --no-figures --markdown '{}' --summary '{}' > '{}' 2>&1",
                                      FDEM_STUDY_REPORT_EXE, study.string(),
                                      (root / "study.md").string(),
                                      (root / "summary.csv").string(), (root / "log").string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(root / "log");
  const std::string md = slurp(root / "study.md");
  // One seed per D3 decides no claim: each is not resolved, or not tested where a test
  // needs an interval of one D3 (claims 2 and 7).
  for (int n = 1; n <= 9; ++n)
    EXPECT_NE(md.find(fmt::format("\n{}. **{}** — ", n, n == 2 || n == 7 ? "not tested" : "not resolved at this ensemble size")),
              std::string::npos)
        << n << "\n" << md;
  EXPECT_NE(md.find("n = 1, no interval"), std::string::npos);
  EXPECT_NE(md.find("Not an ensemble (finished seeds per D3: D3=0: 1, "), std::string::npos) << md;
  EXPECT_EQ(md.find("single sample (not resolved"), std::string::npos);
  EXPECT_EQ(md.find("## Sample scatter"), std::string::npos);
}

TEST(StudyReportExe, EmptyStudyFailsWithAMessage) {
  const fdem::test::TempDir tmp("report_empty");
  const fs::path root = tmp.path;
  const std::string cmd = fmt::format("'{}' '{}' --no-figures --markdown '{}' > '{}' 2>&1",
                                      FDEM_STUDY_REPORT_EXE, root.string(),
                                      (root / "study.md").string(), (root / "log").string());
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_NE(slurp(root / "log").find("no case folder"), std::string::npos);
  EXPECT_FALSE(fs::exists(root / "study.md"));
}
#endif
