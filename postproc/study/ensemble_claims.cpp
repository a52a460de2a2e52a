#include "postproc/study/ensemble_claims.h"

#include "postproc/study/case_groups.h"
#include "postproc/study/ensemble_stats.h"
#include "postproc/study/verdict_rule.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace fdem::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Sample = std::vector<const StudyCase*>;
using Value = std::function<double(const StudyCase&)>;

Value field_value(MetricField f) {
  return [f](const StudyCase& c) { return c.metrics.*f; };
}

bool is_disc(const StudyCase& c) { return c.d3 == 0.0; }

// Values per D3, in D3 order.
struct D3Values {
  double d3 = 0;
  std::vector<double> values;
};
std::vector<D3Values> by_d3(const Sample& s, const Value& v, bool only_irregular) {
  std::vector<D3Values> out;
  for (const StudyCase* c : s) {
    if (only_irregular && is_disc(*c)) continue;
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const D3Values& e) { return std::fabs(e.d3 - c->d3) < 1e-9; });
    if (it == out.end()) {
      out.push_back({c->d3, {}});
      it = out.end() - 1;
    }
    it->values.push_back(v(*c));
  }
  std::sort(out.begin(), out.end(), [](const D3Values& a, const D3Values& b) { return a.d3 < b.d3; });
  return out;
}

std::string interval(double lo, double hi) {
  return fmt::format("[{}, {}]", fmt_num(lo), fmt_num(hi));
}

ClaimPart slope_part(const std::string& label, const Sample& s, const Value& v, int direction,
                     bool only_irregular) {
  std::vector<TrendPoint> pts;
  for (const StudyCase* c : s)
    if (!(only_irregular && is_disc(*c))) pts.push_back({c->d3, v(*c)});
  const SlopeCheck t = check_slope(pts, direction);
  return {label, t.verdict, t.detail, t.brief};
}

// Per-D3 interval of the mean against an upper bound (claims 7, 8d).
ClaimPart bound_part(const std::string& label, const Sample& s, const Value& v, double bound,
                     bool only_irregular) {
  ClaimPart p{label, Verdict::not_tested, {}, {}};
  std::vector<Verdict> vs;
  std::string per;
  double worst_high = kNaN;
  for (const auto& g : by_d3(s, v, only_irregular)) {
    const SampleStats st = sample_stats(g.values);
    const Verdict vd = bound_verdict(st.low, st.high, bound);
    vs.push_back(vd);
    if (std::isfinite(st.high) && !(st.high <= worst_high)) worst_high = st.high;
    per += fmt::format("{}D3={}: {} {}", per.empty() ? "" : ", ", g.d3, fmt_num(st.mean),
                       st.n > 1 ? interval(st.low, st.high) : "(n = 1, no interval)");
  }
  p.verdict = combine(vs);
  p.detail = fmt::format("mean [95 % t-interval] per D3: {}; bound {}", per.empty() ? "no data" : per,
                         fmt_num(bound));
  p.brief = fmt::format("largest upper end {}", fmt_num(worst_high));
  return p;
}

ClaimPart stiffness_part(const Sample& s) {
  ClaimPart p{"stiffer than discs", Verdict::not_tested, {}, {}};
  const Value v = field_value(&CaseMetrics::stiffness_q);
  std::vector<double> disc;
  for (const StudyCase* c : s)
    if (is_disc(*c)) disc.push_back(v(*c));
  const auto irregular = by_d3(s, v, true);
  if (disc.empty() || irregular.empty()) {
    p.detail = "needs the disc case and at least one irregular D3";
    p.brief = "no data";
    return p;
  }
  std::vector<Verdict> vs;
  std::string per;
  double smallest_low = kNaN;
  for (const auto& g : irregular) {
    const DifferenceInterval d = welch_difference(g.values, disc);
    const Verdict vd = sign_verdict(d.low, d.high, +1);
    vs.push_back(vd);
    if (std::isfinite(d.low) && !(d.low >= smallest_low)) smallest_low = d.low;
    per += fmt::format("{}D3={}: {} {}", per.empty() ? "" : ", ", g.d3, fmt_num(d.difference),
                       std::isfinite(d.low) ? interval(d.low, d.high) : "(no interval)");
  }
  const SampleStats ds = sample_stats(disc);
  p.verdict = combine(vs);
  p.detail = fmt::format("discs {} Pa (n = {}); irregular − discs, Welch 95 % t-interval (Pa): {}",
                         fmt_num(ds.mean), ds.n, per);
  p.brief = fmt::format("smallest lower end {} Pa", fmt_num(smallest_low));
  return p;
}

// Claim 5's relative rise: a_t/ā_t0 − a_c/ā_c0 per case, against D3 (irregular cases).
ClaimPart relative_rise_part(const Sample& s) {
  const auto ac = by_d3(s, field_value(&CaseMetrics::peak_ac), true);
  const auto at = by_d3(s, field_value(&CaseMetrics::peak_at), true);
  if (ac.empty() || at.empty())
    return {"relative rise a_t > a_c", Verdict::not_tested, "no irregular cases", "no data"};
  const double ac0 = sample_stats(ac.front().values).mean,
               at0 = sample_stats(at.front().values).mean;
  const Value rel = [ac0, at0](const StudyCase& c) {
    return c.metrics.peak_at / std::fabs(at0) - c.metrics.peak_ac / std::fabs(ac0);
  };
  ClaimPart p = slope_part("relative rise a_t > a_c", s, rel, +1, true);
  p.detail = fmt::format(
      "d(a_t/{} − a_c/{})/dD3 (the means at D3={}): {}", fmt_num(at0), fmt_num(ac0),
      ac.front().d3, p.detail);
  return p;
}

ClaimPart disc_mb_part(const Sample& s, const ClaimOptions& opt) {
  ClaimPart p{"discs M_b ≈ 0", Verdict::not_tested, {}, {}};
  std::vector<double> disc;
  for (const StudyCase* c : s)
    if (is_disc(*c)) disc.push_back(std::fabs(c->metrics.mb_plateau));
  double smallest = kNaN;
  for (const auto& g : by_d3(s, field_value(&CaseMetrics::mb_plateau), true)) {
    const double m = sample_stats(g.values).mean;
    if (std::isfinite(m) && !(m >= smallest)) smallest = m;
  }
  if (disc.empty() || !std::isfinite(smallest)) {
    p.detail = "discs vs irregular M_b: no data";
    p.brief = "no data";
    return p;
  }
  const SampleStats st = sample_stats(disc);
  const double bound = opt.disc_mb_tolerance * smallest;
  p.verdict = bound_verdict(st.low, st.high, bound);
  p.detail = fmt::format("discs |M_b|: mean {} {} (95 % t-interval) vs {} × smallest irregular mean {} = {}",
                         fmt_num(st.mean),
                         st.n > 1 ? interval(st.low, st.high) : "(n = 1, no interval)",
                         opt.disc_mb_tolerance, fmt_num(smallest), fmt_num(bound));
  p.brief = fmt::format("upper end {} vs {}", fmt_num(st.high), fmt_num(bound));
  return p;
}

// Claim 8c: M_b reaches its plateau near the contraction–dilation transition.
ClaimPart rise_part(const Sample& s, const ClaimOptions& opt) {
  ClaimPart p{"rise near the transition", Verdict::not_tested, {}, {}};
  const Value log_ratio = [](const StudyCase& c) {
    const double r = c.metrics.mb_rise_strain / c.metrics.eps_at_max_contraction;
    return r > 0 && std::isfinite(r) ? std::log(r) : kNaN;
  };
  const double lim = std::log(opt.rise_factor);
  std::vector<Verdict> vs;
  std::string per;
  for (const auto& g : by_d3(s, log_ratio, true)) {
    const SampleStats st = sample_stats(g.values);
    const Verdict vd = band_verdict(st.low, st.high, -lim, lim);
    vs.push_back(vd);
    per += fmt::format("{}D3={}: {} {} ({})", per.empty() ? "" : ", ", g.d3,
                       fmt_num(std::exp(st.mean)),
                       st.n > 1 ? interval(std::exp(st.low), std::exp(st.high))
                                : "(n = 1, no interval)",
                       verdict_name(vd));
  }
  p.verdict = combine(vs);
  p.detail = fmt::format(
      "rise strain / ε_a at max contraction, geometric mean [95 % t-interval of the mean "
      "log] per D3, within ×/÷{}: {}",
      opt.rise_factor, per.empty() ? "no irregular cases" : per);
  p.brief = verdict_name(p.verdict);
  return p;
}

const char* const kSlopeTest =
    "least-squares slope of the per-case values against D3 over every seed, 95 % Student "
    "t-interval on n − 2 dof: holds if it excludes 0 with the claimed sign, does not hold "
    "if it excludes 0 with the other sign, else not resolved";

std::string claim_test(int number, const ClaimOptions& opt) {
  switch (number) {
    case 2:
      return "per irregular D3, Welch's 95 % t-interval of mean stiffness − mean of the "
             "discs: holds if every one is above 0, does not hold if one is below 0";
    case 3: return std::string(kSlopeTest) + "; both slopes";
    case 5:
      return std::string(kSlopeTest) +
             "; for a_c, a_t and for a_t/ā_t0 − a_c/ā_c0 (ā_0: means at the smallest "
             "irregular D3), whose slope is the difference of the relative slopes";
    case 7:
      return fmt::format(
          "per D3, 95 % t-interval of the mean misfit: holds if every upper end ≤ {}, does "
          "not hold if a lower end > {}",
          opt.sff_tolerance, opt.sff_tolerance);
    case 8:
      return std::string("(a) 95 % t-interval of the discs' mean |M_b| against the bound; (b) ") +
             kSlopeTest +
             "; (c) per irregular D3, 95 % t-interval of the mean log ratio inside ± ln of the "
             "factor; (d) per irregular D3, 95 % t-interval of the mean std/mean below the bound";
    default: return kSlopeTest;
  }
}

}  // namespace

std::vector<ClaimPart> ensemble_claim_parts(int number, const Sample& s,
                                            const ClaimOptions& opt) {
  const auto f = field_value;
  switch (number) {
    case 1: return {slope_part("peak q/p", s, f(&CaseMetrics::peak_qp), +1, false)};
    case 2: return {stiffness_part(s)};
    case 3:
      return {slope_part("max ε_v", s, f(&CaseMetrics::max_contraction), +1, false),
              slope_part("final dilation rate −dε_v/dε_a", s, f(&CaseMetrics::dilation_rate),
                         +1, false)};
    case 4: return {slope_part("residual q/p", s, f(&CaseMetrics::residual_qp), +1, false)};
    case 5:
      return {slope_part("peak a_c", s, f(&CaseMetrics::peak_ac), +1, true),
              slope_part("peak a_t", s, f(&CaseMetrics::peak_at), +1, true),
              relative_rise_part(s)};
    case 6: return {slope_part("peak a_n", s, f(&CaseMetrics::peak_an), -1, true)};
    case 7:
      return {bound_part("RMS(q/p − ½(a_c+a_n+a_t)) / peak q/p", s, f(&CaseMetrics::sff_rel),
                         opt.sff_tolerance, false)};
    case 8:
      return {disc_mb_part(s, opt),
              slope_part("plateau (mean over 2nd half)", s, f(&CaseMetrics::mb_plateau), +1,
                         false),
              rise_part(s, opt),
              bound_part("plateau std/mean", s, f(&CaseMetrics::mb_plateau_rel_std),
                         opt.plateau_rel_std, true)};
    case 9:
      return {slope_part("final rotation mobility (rad)", s,
                         f(&CaseMetrics::final_rotation_mobility), -1, false)};
  }
  return {};
}

std::vector<Claim> evaluate_paper_claims(const std::vector<StudyCase>& cases,
                                            const ClaimOptions& opt) {
  const Sample all = default_rate_cases(cases), odd = default_rate_cases(cases, 1),
               even = default_rate_cases(cases, 0);
  const bool halves = !odd.empty() && !even.empty();
  std::vector<Claim> out;
  for (int number = 1; number <= 9; ++number) {
    Claim c;
    c.number = number;
    c.statement = claim_statement(number);
    c.reading = claim_reading(c.number, opt);
    c.test = claim_test(c.number, opt);
    const auto parts = ensemble_claim_parts(c.number, all, opt);
    const auto parts_odd = ensemble_claim_parts(c.number, odd, opt);
    const auto parts_even = ensemble_claim_parts(c.number, even, opt);
    const auto find = [](const std::vector<ClaimPart>& ps, const std::string& label) {
      for (const auto& p : ps)
        if (p.label == label) return p;
      return ClaimPart{label, Verdict::not_tested, "", "no data"};
    };
    std::vector<PartVerdicts> verdicts;
    for (const auto& p : parts) {
      const ClaimPart po = find(parts_odd, p.label), pe = find(parts_even, p.label);
      const PartVerdicts pv{p.verdict, po.verdict, pe.verdict};
      verdicts.push_back(pv);
      const Verdict v = replicated_verdict(pv);
      c.evidence += fmt::format(
          "{}{}: {} [{}{}]", c.evidence.empty() ? "" : "; ", p.label, p.detail,
          verdict_name(v),
          v != p.verdict ? fmt::format(": all seeds {}, not replicated in both halves",
                                       verdict_name(p.verdict))
                         : "");
      c.halves += fmt::format("{}{}: odd seeds {} ({}), even seeds {} ({})",
                              c.halves.empty() ? "" : "; ", p.label, verdict_name(po.verdict),
                              po.brief, verdict_name(pe.verdict), pe.brief);
    }
    if (!halves) c.halves = "not available (all seeds odd or all even): no part is replicated";
    c.verdict = combine_verdicts(verdicts);
    out.push_back(c);
  }
  return out;
}

}  // namespace fdem::study
