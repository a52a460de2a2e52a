// The batch runner's options (run_options.h) and its plan (study_plan.h): a missing
// value, an unknown option, bad numbers and --var settings refused with the runner's
// message; the strain rate of the inertial number, per case at its own pressure; the
// case-list settings; --case and --case-index.
#include "postproc/study/run_options.h"
#include "postproc/study/study_plan.h"

#include "temp_dir.h"  // tests/core

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

using namespace fdem::study;

namespace {

const std::string kSource = FDEM_SOURCE_DIR;

// The message a command line is refused with ("" if it is not).
std::string refusal(const std::vector<std::string>& args) {
  try {
    plan_study(parse_run_options(args), kSource);
  } catch (const RunOptionError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> selected_names(const StudyPlan& p) {
  std::vector<std::string> out;
  for (const auto& c : p.selected) out.push_back(c.line.name);
  return out;
}

}  // namespace

TEST(StudyRunOptions, AnOptionWithoutItsValueOrUnknownIsRefused) {
  EXPECT_EQ(refusal({"--jobs"}), "option --jobs needs a value");
  EXPECT_EQ(refusal({"--study", "--no-report"}), "option --study needs a value");
  EXPECT_EQ(refusal({"--var", "dt_safety"}), "--var needs a NAME and a VALUE (--var NAME VALUE)");
  EXPECT_EQ(refusal({"--var", "dt_safety", "--list"}), "--var needs a NAME and a VALUE (--var NAME VALUE)");
  try {
    parse_run_options({"--frobnicate", "1"});
    FAIL();
  } catch (const RunOptionError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown option '--frobnicate'");
    EXPECT_TRUE(e.with_usage);
  }
  // --help stops reading: what follows is not checked.
  EXPECT_TRUE(parse_run_options({"--help", "--jobs"}).help);
  EXPECT_NE(run_usage().find("--retry-ranks N"), std::string::npos);
}

TEST(StudyRunOptions, NumbersAreRefusedNamingOptionAndValue) {
  EXPECT_EQ(refusal({"--jobs", "0"}), "--jobs must be an integer >= 1, not '0'");
  EXPECT_EQ(refusal({"--retry-ranks", "-1"}), "--retry-ranks must be an integer >= 0, not '-1'");
  EXPECT_EQ(refusal({"--n", "1.5"}), "--n must be an integer >= 1, not '1.5'");
  EXPECT_EQ(refusal({"--case-index", "x"}), "--case-index must be an integer >= 0, not 'x'");
  EXPECT_EQ(refusal({"--poll", "0"}), "--poll must be a positive number, not '0'");
  EXPECT_EQ(refusal({"--strain-rate", "1e"}), "--strain-rate must be a positive number, not '1e'");
  EXPECT_EQ(refusal({"--seed", "-1"}), "--seed must be a non-negative integer, not '-1'");
  EXPECT_EQ(refusal({"--seeds", "0"}), "--seeds must be a positive integer, not '0'");
  EXPECT_EQ(refusal({"--jobs", "007", "--poll", ".5", "--target-strain", "+3e-1"}), "");
}

TEST(StudyRunOptions, AVarIsASettingOfTheDefaultsGivenOnceThatTheRunnerDoesNotSet) {
  EXPECT_EQ(refusal({"--var", "target_strain", "0.1"}), "--var target_strain 0.1: give --target-strain");
  EXPECT_EQ(refusal({"--var", "resume", "x"}), "--var resume x: set by run_study.sh for each case");
  EXPECT_EQ(refusal({"--var", "kn_typo", "1"}), "--var kn_typo 1: not a setting of input_scripts/in.fdem_defaults");
  EXPECT_EQ(refusal({"--var", "kn", "1", "--var", "kn", "2"}), "--var kn given twice ('1', '2')");
  const StudyPlan p = plan_study(parse_run_options({"--var", "dt_safety", "0.35"}), kSource);
  EXPECT_EQ(p.dt_safety, "0.35");
  EXPECT_EQ(plan_study(parse_run_options({}), kSource).dt_safety, "0.3");  // in.fdem_defaults'
}

TEST(StudyRunOptions, TheRateIsThatOfTheInertialNumberAtEachCasesPressure) {
  RunOptions o;
  EXPECT_EQ(strain_rate_at(o, "1e6"), "1.00117");  // I = 6.7e-4, d = 13 mm, rho = 2650
  EXPECT_EQ(strain_rate_at(o, "4e6"), "2.00234");  // ~ sqrt(p)
  CaseLine slow;
  slow.rate_factor = "0.25";
  EXPECT_EQ(case_strain_rate(o, "1.00117", slow), "0.250292");  // the committed slow4 cases' rate
  CaseLine dense;
  dense.rate_factor = "1";
  dense.vars = {{"pressure", "4000000"}};
  EXPECT_EQ(case_strain_rate(o, "1.00117", dense), "2.00234");
  o.strain_rate = "2";  // given: one rate for all
  EXPECT_EQ(case_strain_rate(o, "2", dense), "2");
  EXPECT_EQ(case_strain_rate(o, "2", slow), "0.5");
}

TEST(StudyRunOptions, CaseAndCaseIndexSelectOneCaseOfTheList) {
  const std::vector<std::string> d3 = {"--d3", "0 0.06 0.12"};
  auto args = [&](std::vector<std::string> more) {
    more.insert(more.begin(), d3.begin(), d3.end());
    return parse_run_options(more);
  };
  EXPECT_EQ(selected_names(plan_study(args({"--case-index", "3"}), kSource)),
            std::vector<std::string>{"d3_0.12_seed2"});
  EXPECT_EQ(selected_names(plan_study(args({"--case", "d3_0.06"}), kSource)), std::vector<std::string>{"d3_0.06"});
  EXPECT_FALSE(args({"--case", "d3_0.06"}).report);  // one array task: no report
  EXPECT_EQ(refusal({"--d3", "0 0.06 0.12", "--case-index", "5"}), "no case '#5' (see --list)");
  EXPECT_EQ(refusal({"--case", "nope"}), "no case 'nope' (see --list)");
  EXPECT_EQ(plan_study(args({}), kSource).selected.size(), 5u);
}

TEST(StudyRunOptions, ACaseListSetsTheSharedSettingsAndItsCasesSettingsAreChecked) {
  fdem::test::TempDir tmp("run_options");
  std::ofstream(tmp / "list.json") << R"({"study": "t", "grains": 2, "seeds": 2, "target_strain": 0.01,
    "cases": [{"name": "a", "d3": 0.1}, {"name": "b", "d3": 0, "vars": {"pressure": 4e6}}]})";
  const StudyPlan p = plan_study(parse_run_options({"--cases", tmp / "list.json"}), kSource);
  EXPECT_EQ(p.study_name, "t");
  EXPECT_EQ(p.options.n_grains, "2");
  EXPECT_EQ(p.options.seeds, "2");
  EXPECT_EQ(p.options.target, "0.01");
  ASSERT_EQ(p.cases.size(), 4u);
  EXPECT_EQ(p.cases[1].line.name, "b_s1");
  EXPECT_EQ(p.cases[1].strain_rate, "2.00234");
  EXPECT_EQ(plan_header(p), "study out/study: 4 cases (seeds 1..2 per case), n=2, eps_a=0.01, rate 1.00117 1/s "
                            "(I=6.7e-4 at d=0.013 m, p=1e6 Pa), 2 ranks x 1 jobs");
  EXPECT_EQ(refusal({"--cases", tmp / "list.json", "--var", "pressure", "1e6"}),
            "--var pressure: case b_s1 of " + tmp / "list.json" + " sets it itself");
  EXPECT_EQ(refusal({"--seeds", "2", "--cases", tmp / "list.json"}),
            "--seeds: the case list " + tmp / "list.json" + " defines the cases, grains, seeds and strain");
  std::ofstream(tmp / "typo.json") << R"({"study": "t", "grains": 2, "target_strain": 0.01,
    "cases": [{"name": "a", "d3": 0.1, "vars": {"presure": 3e6}}]})";
  EXPECT_EQ(refusal({"--cases", tmp / "typo.json"}),
            "case a of " + tmp / "typo.json" + ": setting presure: not a setting of input_scripts/in.fdem_defaults");
}
