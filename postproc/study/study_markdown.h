#pragma once
// docs/study.md: the study's cases, per-case metrics, the paper's claim checklist with
// the deciding numbers, scatter and rate sensitivity, figures, wall times and machine.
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
  std::vector<FigureSpec> figures;  // png paths relative to the markdown file
  std::vector<std::string> extra_figures;  // "caption|relative path" of other images
  std::string machine;
  std::string summary_csv;  // relative path of the summary CSV
  MetricOptions metric_options;
  ClaimOptions claim_options;
};

std::string study_markdown(const StudyReportInput& in);

}  // namespace fdem::study
