#pragma once
// What the batch runner will do, resolved from its options before anything runs: the
// cases (a case list's, or the paper's list of the options) with the strain rate of each,
// the settings the solver runs with, and the executables.
#include "postproc/study/run_options.h"
#include "postproc/study/study_spec.h"

#include <string>
#include <vector>

namespace fdem::study {

struct PlannedCase {
  CaseLine line;
  std::string strain_rate;  // 1/s, "%.6g"
};

struct StudyPlan {
  RunOptions options;  // a case list's grains, seeds and strain in place of the options'
  std::string source_dir, docs, results, study_name = "paper";
  std::string rate;  // the study's: --strain-rate as given, else that of the inertial number at --pressure
  std::string dt_safety, kn;  // the settings the solver runs with (a case of another dt_safety is another run)
  std::vector<PlannedCase> cases;     // every case of the list, in its order
  std::vector<PlannedCase> selected;  // the ones to run (--case / --case-index: that one)
  std::string liggghts, fourier_gen, report_exe, group_report_exe;  // FDEM_* overrides, else the build's
  std::string mpirun;  // FDEM_MPIRUN, else mpirun
};

// The strain rate (1/s) of the inertial number `o.inertial` at `pressure` (Pa):
// I / (d sqrt(rho / p)), printed "%.6g".
std::string strain_rate_at(const RunOptions& o, const std::string& pressure);

// A case's rate: the study's rate (or, without --strain-rate, that of the study's inertial
// number at the case's own `pressure` setting) times its rate factor, "%.6g".
std::string case_strain_rate(const RunOptions& o, const std::string& study_rate, const CaseLine& c);

// The value of a setting the solver runs with: the --var of that name, else the defaults'
// ("" if neither has it).
std::string setting_of_run(const RunOptions& o, const std::vector<std::pair<std::string, std::string>>& defaults,
                           const std::string& name);

// The plan of options `o` (parsed by parse_run_options) of the runner of the source tree
// `source_dir`. Throws RunOptionError naming option, case, setting and value for anything
// it refuses: what check_run_options refuses, the options a case list defines itself, a
// case list that cannot be read, a case setting that is not one of in.fdem_defaults or
// that a --var sets too, a --case that is no case of the list.
StudyPlan plan_study(RunOptions o, const std::string& source_dir);

// "study DIR: N cases (seeds ...), n=..., eps_a=..., rate R 1/s (I=... at d=... m, p=... Pa), R ranks x J jobs".
std::string plan_header(const StudyPlan& p);

}  // namespace fdem::study
