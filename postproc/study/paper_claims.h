#pragma once
// The nine claims of the study paper (docs/method.md "Reference", its Figures 3–8) checked
// against a study.
// Trends use the main D3 series (seed 1, default rate); the sample scatter of each
// quantity is |value(second seed) − value(its reference case)| (largest if several).
#include "postproc/study/study_case.h"
#include "postproc/study/trend_check.h"

#include <string>
#include <vector>

namespace fdem::study {

struct ClaimOptions {
  double sff_tolerance = 0.10;      // claim 7: RMS(q/p − ½Σa) ≤ this × peak q/p, every case
  double disc_mb_tolerance = 0.01;  // claim 8: disc M_b ≤ this × smallest irregular M_b
  double rise_factor = 2.0;         // claim 8: M_b rise strain within ×/÷ this of the
                                    //          contraction–dilation transition strain
  double plateau_rel_std = 0.2;     // claim 8: steady plateau: std/mean over 2nd half
};

struct Claim {
  int number = 0;
  std::string statement;
  Verdict verdict = Verdict::not_tested;
  std::string evidence;  // the numbers that decide it
};

using MetricField = double CaseMetrics::*;

// Sample scatter of one metric (NaN when the study has no scatter case with its
// reference present).
double sample_spread(const std::vector<StudyCase>& cases, MetricField field);

// The main series as trend points of one metric; only_irregular drops the disc case.
std::vector<TrendPoint> main_series(const std::vector<StudyCase>& cases, MetricField field,
                                    bool only_irregular = false);

std::vector<Claim> evaluate_paper_claims(const std::vector<StudyCase>& cases,
                                         const ClaimOptions& opt = {});

// Rate sensitivity: each rate case against its reference (same packing, default rate).
struct RateComparison {
  std::string name, reference;
  double rate_factor = 1;
  double peak_qp = 0, peak_qp_ref = 0;
  double residual_qp = 0, residual_qp_ref = 0;
  double max_contraction = 0, max_contraction_ref = 0;
  double inertial_number = 0, inertial_number_ref = 0;
};
std::vector<RateComparison> compare_rates(const std::vector<StudyCase>& cases);

}  // namespace fdem::study
