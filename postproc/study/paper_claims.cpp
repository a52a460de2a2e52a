#include "postproc/study/paper_claims.h"

#include "postproc/study/case_groups.h"
#include "postproc/study/ensemble_claims.h"
#include "postproc/study/summary_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace fdem::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const StudyCase* find_case(const std::vector<StudyCase>& cases, const std::string& name) {
  for (const auto& c : cases)
    if (c.name == name) return &c;
  return nullptr;
}

// The main series: per D3 the role-main case with the lowest seed (old studies: the
// seed-1 case d3_<D3>; partly run ensembles: d3_<D3>_s1).
std::vector<const StudyCase*> series_cases(const std::vector<StudyCase>& cases) {
  std::vector<const StudyCase*> out;
  for (const auto& c : cases) {
    if (c.role != CaseRole::main) continue;
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const StudyCase* s) { return std::fabs(s->d3 - c.d3) < 1e-9; });
    if (it == out.end()) out.push_back(&c);
    else if (std::tie(c.seed, c.name) < std::tie((*it)->seed, (*it)->name)) *it = &c;
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const StudyCase* a, const StudyCase* b) { return a->d3 < b->d3; });
  return out;
}

const StudyCase* disc_case(const std::vector<StudyCase>& cases) {
  for (const StudyCase* c : series_cases(cases))
    if (c->d3 == 0.0) return c;
  return nullptr;
}

Claim make_claim(int number, std::string statement, Verdict verdict, std::string evidence) {
  Claim c;
  c.number = number;
  c.statement = std::move(statement);
  c.verdict = verdict;
  c.evidence = std::move(evidence);
  return c;
}

Claim trend_claim(int number, const char* statement, const std::vector<StudyCase>& cases,
                  MetricField field, const char* what, int direction,
                  bool only_irregular = false) {
  const TrendCheck t =
      check_trend(main_series(cases, field, only_irregular), direction,
                  sample_spread(cases, field));
  return make_claim(number, statement, t.verdict, fmt::format("{}: {}", what, t.detail));
}

// Claim 2: every irregular case is stiffer than the discs by more than the scatter.
Claim stiffness_claim(const std::vector<StudyCase>& cases) {
  Claim c = make_claim(2, "irregular grains give a stiffer initial response than discs",
                       Verdict::not_tested, {});
  const StudyCase* disc = disc_case(cases);
  const auto irregular = main_series(cases, &CaseMetrics::stiffness_q, true);
  const double spread = sample_spread(cases, &CaseMetrics::stiffness_q);
  if (!disc || irregular.empty()) {
    c.verdict = Verdict::not_tested;
    c.evidence = "needs the disc case and at least one irregular case";
    return c;
  }
  const auto softest = *std::min_element(
      irregular.begin(), irregular.end(),
      [](const TrendPoint& a, const TrendPoint& b) { return a.value < b.value; });
  c.verdict = check_exceeds(softest.value, disc->metrics.stiffness_q, spread);
  c.evidence = fmt::format(
      "secant q–ε_a stiffness: discs {} Pa, softest irregular (D3={}) {} Pa, scatter {} Pa",
      fmt_num(disc->metrics.stiffness_q), softest.d3, fmt_num(softest.value),
      fmt_num(spread));
  return c;
}

Claim contraction_dilation_claim(const std::vector<StudyCase>& cases) {
  const auto a = check_trend(main_series(cases, &CaseMetrics::max_contraction), +1,
                             sample_spread(cases, &CaseMetrics::max_contraction));
  const auto b = check_trend(main_series(cases, &CaseMetrics::dilation_rate), +1,
                             sample_spread(cases, &CaseMetrics::dilation_rate));
  return make_claim(3, "higher D3 gives more initial contraction and more dilation later",
          combine({a.verdict, b.verdict}),
          fmt::format("max ε_v: {} [{}]; final dilation rate −dε_v/dε_a: {} [{}]", a.detail,
                      verdict_name(a.verdict), b.detail, verdict_name(b.verdict)));
}

// Claim 5 (irregular cases, as the paper's Fig. 4): both peaks rise with D3 and the
// relative rise of a_t exceeds that of a_c ("marginally" vs "clearly").
Claim anisotropy_claim(const std::vector<StudyCase>& cases) {
  const auto ac_pts = main_series(cases, &CaseMetrics::peak_ac, true);
  const auto at_pts = main_series(cases, &CaseMetrics::peak_at, true);
  const auto ac = check_trend(ac_pts, +1, sample_spread(cases, &CaseMetrics::peak_ac));
  const auto at = check_trend(at_pts, +1, sample_spread(cases, &CaseMetrics::peak_at));
  Verdict ratio = Verdict::not_tested;
  double rel_ac = kNaN, rel_at = kNaN;
  if (ac.verdict != Verdict::not_tested && at.verdict != Verdict::not_tested) {
    auto rel = [](const std::vector<TrendPoint>& p, double change) {
      const auto lo = std::min_element(p.begin(), p.end(), [](auto& a, auto& b) {
        return a.d3 < b.d3;
      });
      return change / std::fabs(lo->value);
    };
    rel_ac = rel(ac_pts, ac.change);
    rel_at = rel(at_pts, at.change);
    ratio = rel_at > rel_ac ? Verdict::holds : Verdict::does_not_hold;
  }
  return make_claim(5, "a_c marginally higher, a_t clearly higher with D3 (peaks, irregular cases)",
          combine({ac.verdict, at.verdict, ratio}),
          fmt::format("peak a_c: {} [{}]; peak a_t: {} [{}]; relative rise a_c {} vs a_t {} "
                      "[{}]",
                      ac.detail, verdict_name(ac.verdict), at.detail,
                      verdict_name(at.verdict), fmt_num(rel_ac), fmt_num(rel_at),
                      verdict_name(ratio)));
}

Claim sff_claim(const std::vector<StudyCase>& cases, const ClaimOptions& opt) {
  double worst = kNaN;
  std::string per_case;
  for (const StudyCase* c : series_cases(cases)) {
    if (!std::isfinite(c->metrics.sff_rel)) continue;
    if (!(c->metrics.sff_rel <= worst)) worst = c->metrics.sff_rel;
    per_case += fmt::format("{}D3={}: {}", per_case.empty() ? "" : ", ", c->d3,
                            fmt_num(c->metrics.sff_rel));
  }
  const Verdict v = std::isfinite(worst)
                        ? (worst <= opt.sff_tolerance ? Verdict::holds : Verdict::does_not_hold)
                        : Verdict::not_tested;
  return make_claim(7, "q/p ≈ ½(a_c + a_n + a_t) (stress–force–fabric)", v,
          fmt::format("RMS(q/p − ½(a_c+a_n+a_t)) / peak q/p: {}; worst {} (tolerance {})",
                      per_case.empty() ? "no data" : per_case, fmt_num(worst),
                      fmt_num(opt.sff_tolerance)));
}

Claim blocking_moment_claim(const std::vector<StudyCase>& cases, const ClaimOptions& opt) {
  std::vector<Verdict> parts;
  std::string ev;
  // (a) zero for discs, relative to the smallest irregular plateau.
  const StudyCase* disc = disc_case(cases);
  const auto irregular = main_series(cases, &CaseMetrics::mb_plateau, true);
  double smallest = kNaN;
  for (const auto& p : irregular)
    if (!(p.value >= smallest)) smallest = p.value;
  if (disc && std::isfinite(disc->metrics.mb_plateau) && std::isfinite(smallest)) {
    parts.push_back(std::fabs(disc->metrics.mb_plateau) <= opt.disc_mb_tolerance * smallest
                        ? Verdict::holds
                        : Verdict::does_not_hold);
    ev += fmt::format("discs M_b {} vs smallest irregular {} (tolerance ×{}) [{}]; ",
                      fmt_num(disc->metrics.mb_plateau), fmt_num(smallest),
                      opt.disc_mb_tolerance, verdict_name(parts.back()));
  } else {
    parts.push_back(Verdict::not_tested);
    ev += "discs vs irregular M_b: no data [not tested]; ";
  }
  // (b) higher plateau for higher D3.
  const auto t = check_trend(main_series(cases, &CaseMetrics::mb_plateau), +1,
                             sample_spread(cases, &CaseMetrics::mb_plateau));
  parts.push_back(t.verdict);
  ev += fmt::format("plateau (mean over 2nd half): {} [{}]; ", t.detail,
                    verdict_name(t.verdict));
  // (c) quick rise near the contraction–dilation transition, (d) steady plateau.
  std::string rise, steady;
  for (const StudyCase* sc : series_cases(cases)) {
    const StudyCase& c = *sc;
    if (c.d3 == 0.0) continue;
    const auto& m = c.metrics;
    Verdict vr = Verdict::not_tested, vs = Verdict::not_tested;
    if (std::isfinite(m.mb_rise_strain) && std::isfinite(m.eps_at_max_contraction) &&
        m.eps_at_max_contraction > 0)
      vr = (m.mb_rise_strain <= opt.rise_factor * m.eps_at_max_contraction &&
            m.mb_rise_strain >= m.eps_at_max_contraction / opt.rise_factor)
               ? Verdict::holds
               : Verdict::does_not_hold;
    if (std::isfinite(m.mb_plateau_rel_std))
      vs = m.mb_plateau_rel_std <= opt.plateau_rel_std ? Verdict::holds
                                                       : Verdict::does_not_hold;
    parts.push_back(vr);
    parts.push_back(vs);
    rise += fmt::format("{}D3={}: {} vs {} [{}]", rise.empty() ? "" : ", ", c.d3,
                        fmt_num(m.mb_rise_strain), fmt_num(m.eps_at_max_contraction),
                        verdict_name(vr));
    steady += fmt::format("{}D3={}: {} [{}]", steady.empty() ? "" : ", ", c.d3,
                          fmt_num(m.mb_plateau_rel_std), verdict_name(vs));
  }
  ev += fmt::format("ε_a at {}% of plateau vs ε_a at max contraction (within ×/÷{}): {}; "
                    "plateau std/mean (≤ {}): {}",
                    100 * MetricOptions{}.rise_level, opt.rise_factor,
                    rise.empty() ? "no irregular cases" : rise, opt.plateau_rel_std,
                    steady.empty() ? "no irregular cases" : steady);
  return make_claim(8,
          "M_b rises quickly to a plateau near the contraction–dilation transition, higher "
          "for higher D3 (0 for discs)",
          combine(parts), ev);
}

}  // namespace

const char* const kSingleSampleMark = "single sample (not resolved statistically)";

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

double sample_spread(const std::vector<StudyCase>& cases, MetricField field) {
  double spread = kNaN;
  const auto series = series_cases(cases);
  for (const auto& c : cases) {
    if (c.role == CaseRole::rate) continue;
    // Old studies: the scatter case names its reference; else the series case of its D3.
    const StudyCase* ref = c.role == CaseRole::scatter ? find_case(cases, c.reference) : nullptr;
    if (!ref)
      for (const StudyCase* s : series)
        if (std::fabs(s->d3 - c.d3) < 1e-9) ref = s;
    if (!ref || ref == &c) continue;
    const double d = std::fabs(c.metrics.*field - ref->metrics.*field);
    if (std::isfinite(d) && !(d <= spread)) spread = d;
  }
  return spread;
}

std::vector<TrendPoint> main_series(const std::vector<StudyCase>& cases, MetricField field,
                                    bool only_irregular) {
  std::vector<TrendPoint> pts;
  for (const StudyCase* c : series_cases(cases))
    if (!(only_irregular && c->d3 == 0.0)) pts.push_back({c->d3, c->metrics.*field});
  return pts;
}

std::vector<Claim> evaluate_paper_claims(const std::vector<StudyCase>& cases,
                                         const ClaimOptions& opt) {
  if (is_ensemble(group_cases(cases))) return evaluate_ensemble_claims(cases, opt);
  return evaluate_single_sample_claims(cases, opt);
}

std::vector<Claim> evaluate_single_sample_claims(const std::vector<StudyCase>& cases,
                                                 const ClaimOptions& opt) {
  std::vector<Claim> out;
  out.push_back(trend_claim(1, "higher D3 gives a higher peak q/p", cases,
                            &CaseMetrics::peak_qp, "peak q/p", +1));
  out.push_back(stiffness_claim(cases));
  out.push_back(contraction_dilation_claim(cases));
  out.push_back(trend_claim(4, "higher D3 gives a higher residual q/p", cases,
                            &CaseMetrics::residual_qp, "residual q/p", +1));
  out.push_back(anisotropy_claim(cases));
  out.push_back(trend_claim(6, "peak a_n is lower for higher D3 (irregular cases)", cases,
                            &CaseMetrics::peak_an, "peak a_n", -1, true));
  out.push_back(sff_claim(cases, opt));
  out.push_back(blocking_moment_claim(cases, opt));
  out.push_back(trend_claim(9, "higher D3 gives a lower rotation mobility", cases,
                            &CaseMetrics::final_rotation_mobility,
                            "final rotation mobility (rad)", -1));
  const std::string trend_test =
      "one case per D3 (the main series); the change from the smallest to the largest D3 "
      "must exceed the sample scatter (seed-to-seed difference at one D3) with no step "
      "back larger than it; no statistical test";
  for (auto& c : out) {
    c.single_sample = true;
    c.reading = claim_reading(c.number, opt);
    switch (c.number) {
      case 2:
        c.test = "one case per D3; the softest irregular case must exceed the discs by more "
                 "than the sample scatter; no statistical test";
        break;
      case 5:
        c.test = trend_test + "; relative rise = change / value at the smallest irregular D3";
        break;
      case 7: c.test = "one case per D3; every case's misfit within the tolerance"; break;
      case 8:
        c.test = "one case per D3; (a), (c), (d) case by case against their thresholds, (b) "
                 "as a trend against the sample scatter; no statistical test";
        break;
      default: c.test = trend_test;
    }
  }
  return out;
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
