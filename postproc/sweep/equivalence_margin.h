#pragma once
// The margin a knob's error is judged against: how far a cheaper setting may move peak and
// post-peak q/p before a user of the study would care (docs/speed_accuracy.md, "The
// decision rule"). The study exists to tell grain shapes apart, so the margin is a
// fraction of the smallest step between adjacent D3 values that the study resolves: a
// setting shown to move a result by less than half that step leaves every resolved step
// at least half its size, on the same side of zero.
#include <string>

namespace fdem::sweep {

struct Margin {
  double peak = 0, post_peak = 0;  // on peak q/p and on post-peak (residual) q/p
  std::string source;              // how it was obtained, for the report
};

// From a study summary (results/study_2000/study_summary.csv, fdem_study_report): the cases of role
// `role`, grouped by D3; for each adjacent pair of D3 values, Welch's 95 % interval of the
// difference of the seed means of peak_qp (and of residual_qp); the smallest |difference|
// whose interval excludes 0, times `fraction`. Throws std::runtime_error naming the file
// if a column is missing or no step of a metric is resolved (then no margin can be
// justified from this study).
Margin margin_from_study(const std::string& summary_csv, double fraction = 0.5,
                         const std::string& role = "main");

}  // namespace fdem::sweep
