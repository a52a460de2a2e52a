#pragma once
// The per-case summary as CSV (one row per case, one column per metric), so the study's
// numbers can be plotted or compared without re-reading every shear.csv.
#include "postproc/study/study_case.h"

#include <string>
#include <vector>

namespace fdem::study {

// Columns: name,role,d3,seed,n_grains,strain_rate,eps_a_reached, then every CaseMetrics
// field by name, then wall_pack_s,wall_consolidate_s,wall_shear_s,steps_consolidate,
// steps_shear. NaN is written as "nan".
std::string summary_csv(const std::vector<StudyCase>& cases);

// The metric columns: (column name, field), in output order; shared with the report.
struct MetricColumn {
  const char* name;
  double CaseMetrics::*field;
};
const std::vector<MetricColumn>& metric_columns();

}  // namespace fdem::study
