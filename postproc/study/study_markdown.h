#pragma once
// docs/study.md: the study's cases, the ensemble (groups by D3 and rate, n, mean, sd,
// 95 % t-interval), the paper's claim checklist with how each claim is read, its test
// and the deciding numbers, rate sensitivity, per-case metrics, figures,
// wall times and machine.
#include "postproc/study/case_groups.h"
#include "postproc/study/case_metrics.h"
#include "postproc/study/gnuplot_figures.h"
#include "postproc/study/paper_claims.h"
#include "postproc/study/study_case.h"

#include <string>
#include <vector>

namespace fdem::study {

struct StudyReportInput {
  std::string study_dir;  // as given on the command line (shown, not resolved)
  std::vector<StudyCase> cases;
  std::vector<Claim> claims;
  std::vector<RateComparison> rates;
  std::vector<CaseGroup> groups;            // group_cases(cases)
  bool ensemble = false;                    // is_ensemble(groups)
  std::vector<RateEnsemble> rate_ensembles; // compare_rates_ensemble(cases)
  std::vector<std::string> notes;           // e.g. duplicate seeds left out
  std::vector<FigureSpec> figures;  // png paths relative to the markdown file
  std::vector<std::string> extra_figures;  // "caption|relative path" of other images
  std::string machine;
  std::string summary_csv;  // relative path of the summary CSV
  MetricOptions metric_options;
  ClaimOptions claim_options;
  // A second run of the same study (fdem_study_report --rerun DIR): its folder, cases
  // and claims, set beside this run's; empty claims: none given.
  std::string rerun_dir;
  std::vector<StudyCase> rerun_cases;
  std::vector<Claim> rerun_claims;
};

// The report's re-run section: how many cases the two runs share (same D3, seed and rate)
// and how many of those have the very same shear curve (a case reproduced bit for bit is
// no independent realisation), then per claim this run's verdict, the re-run's and whether
// they agree, and the count of those that do.
std::string rerun_section(const StudyReportInput& in);

std::string study_markdown(const StudyReportInput& in);

// The report's "Wall time" table: per case the stages' wall seconds and steps (case.json),
// shear steps/s and the total; a last row with the sum over the cases.
std::string timing_table(const std::vector<StudyCase>& cases);

}  // namespace fdem::study
