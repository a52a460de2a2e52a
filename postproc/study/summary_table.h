#pragma once
// The per-case summary as CSV (one row per case, one column per metric), so the study's
// numbers can be plotted or compared without re-reading every shear.csv.
#include "postproc/study/study_case.h"

#include <string>
#include <vector>

namespace fdem::study {

// Columns: name,role,d3,seed,n_grains,strain_rate,eps_a_reached, then every CaseMetrics
// field by name, then wall_pack_s,wall_consolidate_s,wall_shear_s,steps_consolidate,
// steps_shear; then the statistics of the case's group (case_groups.h: same D3 and rate,
// finished cases): group (id), group_n, and per metric METRIC_group_mean,
// METRIC_group_sd, METRIC_group_ci95 (half-width of the 95 % Student t-interval of the
// mean: mean ± ci95; nan for n = 1). NaN is written as "nan".
std::string summary_csv(const std::vector<StudyCase>& cases);

// The metric columns: (column name, field), in output order; shared with the report.
struct MetricColumn {
  const char* name;
  double CaseMetrics::*field;
};
const std::vector<MetricColumn>& metric_columns();

}  // namespace fdem::study
