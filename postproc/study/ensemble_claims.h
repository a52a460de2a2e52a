#pragma once
// The paper's claims as statistical tests on an ensemble (several seeds per D3, default
// rate, finished cases only). Every claim is split into parts, each with a verdict:
//  - a trend over D3 (claims 1, 3, 4, 5, 6, 8b, 9): the least-squares slope of the
//    per-case metric against D3 over all seeds, 95 % Student t-interval on n − 2 dof
//    (check_slope): holds if it excludes 0 with the claimed sign, does not hold if it
//    excludes 0 with the other sign, not resolved at this ensemble size otherwise;
//  - claim 2: per irregular D3, Welch's 95 % interval of mean(stiffness) − mean(discs);
//  - claim 5's relative rise: slope of a_t/ā_t0 − a_c/ā_c0 per case (ā_0: the means at
//    the smallest irregular D3), i.e. the difference of the two relative slopes;
//  - claims 7, 8d: per D3, the 95 % t-interval of the mean against the tolerance
//    (bound_verdict); claim 8a: the discs' mean M_b against the tolerance × smallest
//    irregular mean; claim 8c: per irregular D3, the interval of mean ln(rise strain /
//    transition strain) inside ±ln(rise factor).
// Parts over several D3 are combined (any does not hold → does not hold, else any not
// resolved → not resolved). Every part is evaluated again on the odd seeds and on the
// even seeds; the claim's verdict is the one rule of verdict_rule.h (combine_verdicts):
// a part holds or does not hold only if both halves replicate it, parts combine like a
// minimum.
#include "postproc/study/paper_claims.h"

#include <string>
#include <vector>

namespace fdem::study {

// One part of a claim on one sample of cases.
struct ClaimPart {
  std::string label;  // "peak q/p slope", stable across samples (matched by it)
  Verdict verdict = Verdict::not_tested;
  std::string detail;  // numbers for the report
  std::string brief;   // short numbers for the halves line
};

// The parts of claim `number` (1–9) on the cases `sample` (default-rate, finished).
std::vector<ClaimPart> ensemble_claim_parts(int number,
                                            const std::vector<const StudyCase*>& sample,
                                            const ClaimOptions& opt = {});

// Every claim on all finished default-rate cases, with the odd/even seed halves.
std::vector<Claim> evaluate_paper_claims(const std::vector<StudyCase>& cases,
                                            const ClaimOptions& opt = {});

}  // namespace fdem::study
