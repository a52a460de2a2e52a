#include "postproc/study/paper_claims.h"

#include "postproc/study/case_groups.h"
#include "postproc/study/summary_table.h"

#include <fmt/format.h>

#include <cmath>

namespace fdem::study {
namespace {

const StudyCase* find_case(const std::vector<StudyCase>& cases, const std::string& name) {
  for (const auto& c : cases)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace

std::string claim_statement(int number) {
  switch (number) {
    case 1: return "higher D3 gives a higher peak q/p";
    case 2: return "irregular grains give a stiffer initial response than discs";
    case 3: return "higher D3 gives more initial contraction and more dilation later";
    case 4: return "higher D3 gives a higher residual q/p";
    case 5: return "a_c marginally higher, a_t clearly higher with D3 (peaks, irregular cases)";
    case 6: return "peak a_n is lower for higher D3 (irregular cases)";
    case 7: return "q/p ≈ ½(a_c + a_n + a_t) (stress–force–fabric)";
    case 8:
      return "M_b rises quickly to a plateau near the contraction–dilation transition, higher "
             "for higher D3 (0 for discs)";
    case 9: return "higher D3 gives a lower rotation mobility";
  }
  return "";
}

std::string claim_reading(int number, const ClaimOptions& opt) {
  switch (number) {
    case 1: return "peak q/p (the largest q/p of the shear) increases with D3";
    case 2:
      return "the initial secant stiffness of q against ε_a is higher for every irregular "
             "D3 than for the discs (D3 = 0)";
    case 3:
      return "both the initial contraction (largest ε_v) and the final dilation rate "
             "(−dε_v/dε_a at the end of the shear) increase with D3";
    case 4: return "residual q/p (mean over the end of the shear) increases with D3";
    case 5:
      return "over the irregular cases peak a_c and peak a_t both increase with D3, and "
             "a_t rises more relative to its value at the smallest irregular D3 than a_c "
             "(\"marginally\" vs \"clearly\")";
    case 6: return "peak a_n decreases with D3 over the irregular cases";
    case 7:
      return fmt::format(
          "for every D3, the RMS of q/p − ½(a_c+a_n+a_t) over the shear is at most {} × "
          "peak q/p",
          opt.sff_tolerance);
    case 8:
      return fmt::format(
          "(a) the discs' M_b plateau is at most {} × the smallest irregular plateau; (b) "
          "the plateau (mean over the second half of the strain) increases with D3; (c) for "
          "every irregular D3, M_b reaches {:.0f} % of its plateau within ×/÷{} of the ε_a "
          "of largest contraction (the contraction–dilation transition); (d) the plateau "
          "is steady: std/mean ≤ {}",
          opt.disc_mb_tolerance, 100 * MetricOptions{}.rise_level, opt.rise_factor,
          opt.plateau_rel_std);
    case 9:
      return "the final rotation mobility sqrt(ΣΔθ²/N_p) decreases with D3";
  }
  return "";
}

std::vector<RateComparison> compare_rates(const std::vector<StudyCase>& cases) {
  std::vector<RateComparison> out;
  for (const auto& c : cases) {
    if (c.role != CaseRole::rate) continue;
    // The named reference, else (an ensemble reusing an old-named case) the default-rate
    // case of the same D3 and seed, i.e. the same packing.
    const StudyCase* ref = find_case(cases, c.reference);
    for (const auto& d : cases)
      if (!ref && d.role != CaseRole::rate && d.seed == c.seed && std::fabs(d.d3 - c.d3) < 1e-9)
        ref = &d;
    if (!ref) continue;
    const auto &m = c.metrics, &r = ref->metrics;
    out.push_back({c.name, ref->name, c.rate_factor, m.peak_qp, r.peak_qp, m.residual_qp,
                   r.residual_qp, m.max_contraction, r.max_contraction,
                   m.inertial_number_mean, r.inertial_number_mean});
  }
  return out;
}

std::vector<RateEnsemble> compare_rates_ensemble(const std::vector<StudyCase>& cases) {
  std::vector<RateEnsemble> out;
  const auto groups = group_cases(cases);
  for (const auto& slow : groups) {
    if (!slow.slow) continue;
    const CaseGroup* ref = nullptr;
    for (const auto& g : groups)
      if (!g.slow && std::fabs(g.d3 - slow.d3) < 1e-9) ref = &g;
    if (!ref) continue;
    // Pairs: the same seed, hence the same packing.
    std::vector<std::pair<const StudyCase*, const StudyCase*>> pairs;
    RateEnsemble r;
    r.d3 = slow.d3;
    r.rate_factor = slow.rate_factor;
    for (const StudyCase* s : slow.cases)
      for (const StudyCase* d : ref->cases)
        if (d->seed == s->seed) {
          pairs.push_back({d, s});
          r.seeds.push_back(s->seed);
        }
    if (pairs.empty()) continue;
    for (const auto& m : metric_columns()) {
      std::vector<double> a, b, diff;
      for (const auto& [d, s] : pairs) {
        a.push_back(d->metrics.*(m.field));
        b.push_back(s->metrics.*(m.field));
        diff.push_back(s->metrics.*(m.field) - d->metrics.*(m.field));
      }
      RateEnsembleRow row{m.name, sample_stats(a), sample_stats(b), sample_stats(diff), {}};
      row.effect = sign_verdict(row.difference.low, row.difference.high, +1);
      r.rows.push_back(row);
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace fdem::study
