#pragma once
// The nine claims of the study paper (docs/method.md "Reference", its Figures 3–8): their
// statements, how each is read, the options of their tests, and the rate comparisons of
// the report. Every claim is a statistical test on the per-case values of every seed
// (ensemble_claims.h), repeated on the odd and on the even seeds; a study with one seed
// per D3 gets the same tests, whose intervals cannot resolve a trend from one sample.
#include "postproc/study/ensemble_stats.h"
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
  std::string reading;   // how the statement is read: what must be true for it to hold
  std::string test;      // the test applied to those numbers
  std::string halves;    // verdicts on the odd and on the even seeds
};

// The statement of claim `number` (1–9), as the report prints it.
std::string claim_statement(int number);

// How claim `number` (1–9) is read: the quantities and the relation between them that
// must be true for it to hold.
std::string claim_reading(int number, const ClaimOptions& opt = {});

using MetricField = double CaseMetrics::*;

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

// Rate sensitivity of an ensemble: each finished slow case paired with the finished
// default-rate case of the same D3 and seed (the same packing); per metric the mean ±
// 95 % t-interval of both groups and of the paired difference slow − default
// (n − 1 dof). `effect` is sign_verdict of the difference's interval against +1:
// holds = the slow rate raises it, does not hold = lowers it, not resolved = no rate
// effect resolved at this ensemble size.
struct RateEnsembleRow {
  std::string metric;
  SampleStats reference, slow, difference;
  Verdict effect = Verdict::not_tested;
};
struct RateEnsemble {
  double d3 = 0, rate_factor = 1;
  std::vector<int> seeds;  // of the pairs
  std::vector<RateEnsembleRow> rows;  // one per metric of the summary table
};
std::vector<RateEnsemble> compare_rates_ensemble(const std::vector<StudyCase>& cases);

}  // namespace fdem::study
