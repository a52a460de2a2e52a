#pragma once
// The margin a knob's error is judged against: how far a cheaper setting may move peak and
// post-peak q/p at one D3 before a user of the study would care (docs/speed_accuracy.md,
// "The decision rule"). The study exists to tell grain shapes apart, so the margin at D3 d
// is half the smallest difference between d and any other D3 value that the study
// resolves. If every D3's error lies within its own margin, a resolved difference between
// d and e moves by less than m_d + m_e ≤ its size: it keeps its sign, and no resolved
// comparison of two shapes can turn around. A D3 whose results are noisy (crystallised
// discs) is resolved only from distant shapes and so gets a wider margin than one whose
// neighbours are resolved.
//
// Four seeds resolve a step of the order of the seed scatter in one ensemble and not in the
// next, so a margin read from one ensemble moves when the ensemble is run again. Given
// several ensembles of the study at settings shown equivalent, the margin at each D3 is the
// smallest any of them sets: a move judged against it protects every comparison that any
// of them resolves, and running the study again can only tighten it.
#include <map>
#include <string>
#include <vector>

namespace fdem::sweep {

struct MetricMargins {
  double peak = 0, post_peak = 0;  // on peak q/p and on post-peak (residual) q/p
};

struct Margin {
  // Per D3 value; a metric is NaN at a D3 the study resolves from no other.
  std::map<double, MetricMargins> by_d3;
  std::string source;  // how it was obtained, for the report
  bool empty() const { return by_d3.empty(); }
  // The margins at `d3` (to 1e-9). Throws std::runtime_error naming the D3 if the study
  // has no such D3 value, or resolves no difference of that D3 from another.
  MetricMargins at(double d3) const;
};

// From a study summary (results/study_2000/study_summary.csv, fdem_study_report): the cases of role
// `role`, grouped by D3; for each pair of D3 values, Welch's 95 % interval of the
// difference of the seed means of peak_qp (and of residual_qp); per D3, the smallest
// |difference| to another D3 whose interval excludes 0, times `fraction`. Throws
// std::runtime_error naming the file if a column is missing or a value is not a number, or
// if no difference of a metric is resolved at all (then no margin can be justified from
// this study).
Margin margin_from_study(const std::string& summary_csv, double fraction = 0.5,
                         const std::string& role = "main");

// The smallest margin of those of `summary_csvs` (each as margin_from_study), per D3 and
// metric; a D3 one of them resolves from no other takes the others' margins. Throws
// std::invalid_argument if the list is empty, and what margin_from_study throws.
Margin margin_from_studies(const std::vector<std::string>& summary_csvs, double fraction = 0.5,
                           const std::string& role = "main");

}  // namespace fdem::sweep
