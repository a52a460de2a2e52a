#pragma once
// The report of a study run from a case list (study_spec.h) other than the paper's: one
// group per case-list entry (its seeds NAME_s<k>), each metric per group as a mean with
// its 95 % t-interval over the seeds, the difference of every group from the first with
// Welch's 95 % interval and its verdict, and the ensemble figures (q/p, ε_v, a_c, a_n,
// a_t against ε_a, ± one standard error). fdem_group_report writes it.
#include <string>
#include <vector>

#include "postproc/study/case_groups.h"
#include "postproc/study/gnuplot_figures.h"
#include "postproc/study/study_case.h"
#include "postproc/study/study_spec.h"

namespace fdem::study {

// One group per entry of `spec`, in its order, holding the finished cases of `cases`
// that are that entry's (NAME_s<k> for the ensemble's seeds, NAME for a single seed).
// Pointers into `cases`, which must outlive the groups.
std::vector<CaseGroup> group_by_entry(const std::vector<StudyCase>& cases, const StudySpec& spec);

// A metric of the report: its name, what it is, and its value for one case.
struct GroupMetric {
  const char* name;
  const char* part;  // the report's table: "strength and volume" or "fabric and forces"
  const char* meaning;
  double (*of)(const CaseMetrics&);
};
const std::vector<GroupMetric>& group_metrics();

// The markdown report. `figures`: the rendered ensemble figures, png paths relative to
// the report.
// `critical_state`: its section (critical_state_line.h), "" for none.
std::string group_report_markdown(const StudySpec& spec, const std::vector<CaseGroup>& groups,
                                  const std::vector<FigureSpec>& figures, const std::string& summary_csv,
                                  const std::string& critical_state = "");

}  // namespace fdem::study
