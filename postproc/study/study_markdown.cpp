#include "postproc/study/study_markdown.h"

#include "postproc/study/ensemble_stats.h"
#include "postproc/study/summary_table.h"
#include "postproc/study/trend_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace fdem::study {
namespace {

std::string cases_table(const std::vector<StudyCase>& cases) {
  std::string s =
      "| case | role | D3 | seed | grains | ranks | integrator | strain rate (1/s) | ε_a reached "
      "| mean I | finished |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : cases)
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", c.name,
                     role_name(c.role), c.d3, c.seed, c.n_grains, c.ranks,
                     c.integrator.empty() ? "?" : c.integrator,
                     fmt_num(c.strain_rate), fmt_num(c.metrics.eps_a_reached),
                     fmt_num(c.metrics.inertial_number_mean), c.done ? "yes" : "**no**");
  return s;
}

// The D3 values whose cases ran with more than one integrator of the grains: their
// ensemble mixes integrators, which the tests show to agree within the scatter of
// realisations (docs/fdem_integrator.md); the report says so rather than hide it.
std::string mixed_integrator_note(const std::vector<StudyCase>& cases) {
  std::map<double, std::map<std::string, std::vector<std::string>>> by_d3;
  for (const auto& c : cases) by_d3[c.d3][c.integrator.empty() ? "?" : c.integrator].push_back(c.name);
  std::string s;
  for (const auto& [d3, groups] : by_d3) {
    if (groups.size() < 2) continue;
    std::string parts;
    for (const auto& [integrator, names] : groups) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      parts += fmt::format("{}{} ({})", parts.empty() ? "" : "; ", integrator, list);
    }
    s += fmt::format("- D3 = {}: the cases ran with different integrators of the grains: {}. "
                     "The integrators integrate the same equations and agree within the "
                     "scatter of realisations (tests/plugin/test_disc_path.cpp, "
                     "test_rigid2d.cpp; at 2000 grains docs/speed_accuracy.md, knob "
                     "integrator); the ensemble counts them alike.\n", d3, parts);
  }
  return s.empty() ? s : "\n" + s;
}

// Metrics transposed (one row per metric, one column per case): 26 metrics do not fit
// across a page, 7 cases do.
std::string metrics_table(const std::vector<StudyCase>& cases) {
  std::string s = "| metric |";
  std::string rule = "|---|";
  for (const auto& c : cases) {
    s += fmt::format(" {} |", c.name);
    rule += "---|";
  }
  s += "\n" + rule + "\n";
  for (const auto& m : metric_columns()) {
    s += fmt::format("| {} |", m.name);
    for (const auto& c : cases) s += fmt::format(" {} |", fmt_num(c.metrics.*(m.field)));
    s += "\n";
  }
  return s;
}

// A consolidated sample counts as ordered when its mean |ψ6_j| is at least halfway
// between a contact network of random bond directions (≈ 0.45–0.5 at 4–5 neighbours) and
// a triangular crystal (1): docs/method.md, section 15.
constexpr double kOrderedPsi6 = 0.75;

std::string consolidated_section(const std::vector<StudyCase>& cases) {
  std::string s =
      "Every sample at the end of the frictionless consolidation (the first row of the shear): "
      "solid fraction, coordination and the hexatic bond order of its contact network, "
      "psi6_local (mean |ψ6| of the grains: 1 in a triangular crystal, ≈ 0.45–0.5 for bonds "
      "of random direction) and psi6_global (1 for one crystal, ≈ 0 without long-range "
      "order).\n\n| case | D3 | seed | solid fraction | coordination | psi6_local | "
      "psi6_global | ordered |\n|---|---|---|---|---|---|---|---|\n";
  std::vector<std::string> ordered, disordered;
  for (const auto& c : cases) {
    const auto& m = c.metrics;
    const bool known = !std::isnan(m.psi6_local_initial);
    const bool is_ordered = known && m.psi6_local_initial >= kOrderedPsi6;
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", c.name, c.d3, c.seed,
                     fmt_num(m.solid_fraction_initial), fmt_num(m.coordination_initial),
                     fmt_num(m.psi6_local_initial), fmt_num(m.psi6_global_initial),
                     known ? (is_ordered ? "**yes**" : "no") : "n/a");
    if (known) (is_ordered ? ordered : disordered).push_back(c.name);
  }
  if (ordered.empty() && disordered.empty()) return s + "\nNo sample has a recorded bond order.\n";
  s += fmt::format("\nOrdered (psi6_local ≥ {}): {}. ", kOrderedPsi6,
                   ordered.empty() ? std::string("none") : fmt::format("{}", fmt::join(ordered, ", ")));
  bool disc_ordered = false;
  for (const auto& c : cases)
    if (c.d3 == 0 && c.metrics.psi6_local_initial >= kOrderedPsi6) disc_ordered = true;
  s += disc_ordered
           ? "The D3 = 0 baseline is a polycrystal, not a random packing of discs: its strength "
             "and dilatancy include those of crystalline order, so a difference between D3 = 0 "
             "and the irregular grains mixes the effect of shape with that of order; trends "
             "over the irregular grains alone (claims 5 and 6) are free of it.\n"
           : "The D3 = 0 baseline is not ordered: it is a random packing of discs.\n";
  return s;
}

std::string claims_list(const std::vector<Claim>& claims) {
  std::string s;
  for (const auto& c : claims) {
    s += fmt::format("{}. **{}** — {}.  \n", c.number, verdict_name(c.verdict), c.statement);
    if (!c.reading.empty()) s += fmt::format("   Read as: {}.  \n", c.reading);
    if (!c.test.empty()) s += fmt::format("   Test: {}.  \n", c.test);
    s += fmt::format("   {}", c.evidence);
    if (!c.halves.empty()) s += fmt::format("  \n   Halves: {}", c.halves);
    s += "\n";
  }
  return s;
}

// Mean ± half-width of the 95 % t-interval, and the sd; one value for n = 1.
std::string stats_cell(const SampleStats& st) {
  if (st.n == 0) return "n/a";
  if (st.n == 1) return fmt_num(st.mean);
  return fmt::format("{} ± {} (sd {})", fmt_num(st.mean), fmt_num(st.half_width),
                     fmt_num(st.sd));
}

std::string ensemble_section(const StudyReportInput& in) {
  std::string s;
  int default_cases = 0, d3s = 0;
  std::string per_d3;
  for (const auto& g : in.groups) {
    if (g.slow) continue;
    ++d3s;
    default_cases += static_cast<int>(g.cases.size());
    per_d3 += fmt::format("{}D3={}: {}", per_d3.empty() ? "" : ", ", g.d3, g.cases.size());
  }
  if (in.ensemble)
    s += fmt::format(
        "Ensemble: seeds {} — {} finished default-rate cases over {} D3 values (seeds per "
        "D3: {}). The claims below are statistical tests on every seed, repeated on the odd "
        "and on the even seeds.\n\n",
        seeds_description(in.groups), default_cases, d3s, per_d3);
  else
    s += fmt::format(
        "Not an ensemble (finished seeds per D3: {}): the claims below get the ensemble's "
        "tests, but a D3 with one seed has no interval of its own and the halves have few "
        "cases, so little can be resolved. Run the study with `--seeds N` (N ≥ 2, see "
        "study_howto.md) for verdicts that rest on the scatter of the seeds.\n\n",
        per_d3.empty() ? "none" : per_d3);
  std::string unfinished;
  for (const auto& c : in.cases)
    if (!c.done) unfinished += fmt::format("{}{}", unfinished.empty() ? "" : ", ", c.name);
  if (!unfinished.empty())
    s += fmt::format("Unfinished cases are in no group (their curves stop early): {}.\n\n",
                     unfinished);
  for (const auto& n : in.notes) s += fmt::format("Note: {}.\n\n", n);
  return s;
}

// Per group (columns) and metric (rows): mean ± half-width of the 95 % t-interval (sd).
std::string group_table(const std::vector<CaseGroup>& groups) {
  if (groups.empty()) return "No finished case.\n";
  std::string s = "| metric |", rule = "|---|", n_row = "| n |", seeds_row = "| seeds |";
  for (const auto& g : groups) {
    s += fmt::format(" {} |", g.label);
    rule += "---|";
    n_row += g.cases.size() == 1 ? std::string(" n = 1, no interval |")
                                 : fmt::format(" {} |", g.cases.size());
    std::string seeds;
    for (int x : g.seeds()) seeds += (seeds.empty() ? "" : " ") + std::to_string(x);
    seeds_row += fmt::format(" {} |", seeds);
  }
  s += "\n" + rule + "\n" + n_row + "\n" + seeds_row + "\n";
  for (const auto& m : metric_columns()) {
    s += fmt::format("| {} |", m.name);
    for (const auto& g : groups) {
      std::vector<double> v;
      for (const StudyCase* c : g.cases) v.push_back(c->metrics.*(m.field));
      s += fmt::format(" {} |", stats_cell(sample_stats(v)));
    }
    s += "\n";
  }
  return s;
}

std::string rate_ensemble_table(const std::vector<RateEnsemble>& rates) {
  std::string s;
  for (const auto& r : rates) {
    if (r.seeds.size() < 2) continue;
    std::string seeds;
    for (int x : r.seeds) seeds += (seeds.empty() ? "" : " ") + std::to_string(x);
    s += fmt::format(
        "D3 = {}, rate × {}: {} pairs (seeds {}; each slow case against the default-rate "
        "case of the same seed, i.e. the same packing). Mean ± half-width of the 95 % "
        "t-interval; the difference is paired (n − 1 dof).\n\n",
        r.d3, r.rate_factor, r.seeds.size(), seeds);
    s += "| metric | default rate | slower rate | slower − default | rate effect |\n"
         "|---|---|---|---|---|\n";
    for (const auto& row : r.rows) {
      const char* effect = row.effect == Verdict::holds           ? "resolved: higher when slower"
                           : row.effect == Verdict::does_not_hold ? "resolved: lower when slower"
                           : row.effect == Verdict::not_resolved
                               ? "not resolved at this ensemble size"
                               : "n/a";
      s += fmt::format("| {} | {} | {} | {} | {} |\n", row.metric, stats_cell(row.reference),
                       stats_cell(row.slow), stats_cell(row.difference), effect);
    }
    s += "\n";
  }
  return s;
}

std::string rate_table(const std::vector<RateComparison>& rates) {
  if (rates.empty()) return "No rate-sensitivity case in this study.\n";
  std::string s =
      "| case | reference | rate factor | peak q/p (ref) | residual q/p (ref) | max ε_v (ref) "
      "| mean I (ref) |\n|---|---|---|---|---|---|---|\n";
  auto pair = [](double a, double b) {
    return fmt::format("{} ({}; Δ {})", fmt_num(a), fmt_num(b), fmt_num(a - b));
  };
  for (const auto& r : rates)
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} ({}) |\n", r.name, r.reference,
                     r.rate_factor, pair(r.peak_qp, r.peak_qp_ref),
                     pair(r.residual_qp, r.residual_qp_ref),
                     pair(r.max_contraction, r.max_contraction_ref), fmt_num(r.inertial_number),
                     fmt_num(r.inertial_number_ref));
  return s;
}


}  // namespace

namespace {

// Equal values, NaN equal to NaN (a column a run leaves empty).
bool same_values(const std::vector<double>& a, const std::vector<double>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](double x, double y) {
    return x == y || (std::isnan(x) && std::isnan(y));
  });
}

bool same_curve(const CsvColumns& a, const CsvColumns& b) {
  if (a.names != b.names || a.values.size() != b.values.size()) return false;
  for (std::size_t j = 0; j < a.values.size(); ++j)
    if (!same_values(a.values[j], b.values[j])) return false;
  return true;
}

}  // namespace

std::string rerun_section(const StudyReportInput& in) {
  int shared = 0, identical = 0;
  for (const auto& c : in.cases) {
    if (!c.done) continue;
    for (const auto& r : in.rerun_cases)
      if (r.done && r.seed == c.seed && std::fabs(r.d3 - c.d3) < 1e-9 &&
          std::fabs(r.rate_factor - c.rate_factor) < 1e-9) {
        ++shared;
        identical += same_curve(c.shear, r.shear);
        break;
      }
  }
  std::string s = fmt::format(
      "Another run of the same study, in `{}` ({} cases). Of the {} finished cases the "
      "two runs share (same D3, seed and rate), {} have the very same shear curve, number "
      "for number: the same run on 1 rank with the same integrator reproduces itself bit "
      "for bit, so those are no independent realisations; the other {} are (a granular "
      "sample turns any difference of ranks or integrator into another trajectory of the "
      "same packing). A verdict that differs between the two runs does not survive a "
      "re-run.\n\n| claim | this run | re-run | same verdict |\n|---|---|---|---|\n",
      in.rerun_dir, in.rerun_cases.size(), shared, identical, shared - identical);
  int same = 0, compared = 0;
  for (const auto& c : in.claims) {
    const auto r = std::find_if(in.rerun_claims.begin(), in.rerun_claims.end(),
                                [&](const Claim& x) { return x.number == c.number; });
    if (r == in.rerun_claims.end()) {
      s += fmt::format("| {}. {} | {} | not evaluated | |\n", c.number, c.statement,
                       verdict_name(c.verdict));
      continue;
    }
    ++compared;
    same += r->verdict == c.verdict;
    s += fmt::format("| {}. {} | {} | {} | {} |\n", c.number, c.statement,
                     verdict_name(c.verdict), verdict_name(r->verdict),
                     r->verdict == c.verdict ? "yes" : "**no**");
  }
  s += fmt::format("\n{} of {} verdicts are the same in both runs.\n", same, compared);
  return s;
}

std::string timing_table(const std::vector<StudyCase>& cases) {
  std::string s =
      "| case | pack (s) | consolidate (s) | consolidate steps | shear (s) | shear steps | "
      "shear steps/s | total (s) |\n|---|---|---|---|---|---|---|---|\n";
  double grand = 0;
  for (const auto& c : cases) {
    auto st = [&](const char* n) {
      const auto it = c.stages.find(n);
      return it == c.stages.end() ? StageTiming{} : it->second;
    };
    const auto p = st("pack"), k = st("consolidate"), h = st("shear");
    const double total = p.wall_s + k.wall_s + h.wall_s;
    grand += total;
    s += fmt::format("| {} | {:.1f} | {:.1f} | {} | {:.1f} | {} | {} | {:.1f} |\n", c.name,
                     p.wall_s, k.wall_s, k.steps, h.wall_s, h.steps,
                     h.wall_s > 0 ? fmt_num(h.steps / h.wall_s) : "n/a", total);
  }
  s += fmt::format("| **all** | | | | | | | {:.1f} |\n", grand);
  // The study's own wall time: cases run side by side (--jobs, array tasks), so it is
  // less than their sum; and what a run took, if it stopped and resumed, includes the gap.
  double first = 0, last = 0, timed_sum = 0;
  int timed = 0;
  for (const auto& c : cases) {
    if (!c.started_s || !c.finished_s) continue;
    first = timed ? std::min(first, *c.started_s) : *c.started_s;
    last = timed ? std::max(last, *c.finished_s) : *c.finished_s;
    for (const auto& [stage, t] : c.stages) timed_sum += t.wall_s;
    ++timed;
  }
  if (timed > 0 && last > first)
    s += fmt::format(
        "\nElapsed from the first case's start to the last case's finish (attempts.log, "
        "DONE): **{:.0f} s = {:.2f} h** for the {} of {} cases with both time stamps, whose "
        "own wall times add up to {:.0f} s ({:.2f} cases at a time on average). A study "
        "that was stopped and resumed counts the pause too.\n",
        last - first, (last - first) / 3600, timed, cases.size(), timed_sum,
        timed_sum / (last - first));
  return s;
}

std::string study_markdown(const StudyReportInput& in) {
  const auto& mo = in.metric_options;
  const auto& co = in.claim_options;
  std::string s;
  s += "# FourierDEM study: grain shape (D3) and biaxial shear\n\n";
  s += fmt::format(
      "Generated by `fdem_study_report` from `{}` — do not edit by hand; rerun "
      "`input_scripts/run_study.sh` (or `fdem_study_report`). How to run it: "
      "[study_howto.md](study_howto.md). Per-case numbers: [{}]({}).\n\n",
      in.study_dir, in.summary_csv, in.summary_csv);
  s += "## Cases\n\n" + cases_table(in.cases) + mixed_integrator_note(in.cases) + "\n";
  s += "## Consolidated samples\n\n" + consolidated_section(in.cases) + "\n";
  s += "## Ensemble\n\n" + ensemble_section(in);
  s += "## The paper's claims\n\n";
  s += "Each claim is read as stated under it and tested on the per-case values of every "
       "finished default-rate case (all seeds). Every test is a 95 % confidence interval: "
       "of the least-squares slope of a metric against D3 (Student t, n − 2 degrees of "
       "freedom), of a difference of means (Welch) or of a mean (Student t). An interval "
       "**holds** if it lies wholly on the claimed side (excludes 0 with the claimed sign, "
       "lies below the tolerance or inside the band), **does not hold** if it lies wholly "
       "on the other side, and is **not resolved at this ensemble size** otherwise. One "
       "rule makes every verdict from these: (1) a part tested per D3 holds if every D3 "
       "holds, does not hold if one D3 does not hold, else is not resolved; (2) every part "
       "is tested again on the odd and on the even seeds (two disjoint halves) and holds "
       "(does not hold) only if it holds (does not hold) on all seeds and on both halves, "
       "else it is not resolved: the halves can withhold a verdict they do not "
       "replicate, never make one; (3) a claim holds if every part holds, does not hold "
       "if a part does not hold, else is not resolved. The rule is monotone: replace any "
       "of these intervals by one inside it (more seeds, the mean staying inside the old "
       "interval) and no verdict moves from holds or does not hold to not resolved, nor "
       "from one to the other ([study_howto.md](study_howto.md), \"The verdict "
       "rule\").\n\n";
  s += claims_list(in.claims) + "\n";
  if (!in.rerun_claims.empty())
    s += "## The verdicts on a re-run\n\n" +
         rerun_section(in) + "\n";
  s += "## Per-group statistics\n\n";
  s += "Cases grouped by D3 and rate (finished cases only). Each cell: mean ± half-width "
       "of the 95 % confidence interval of the mean (Student t-interval, mean ± "
       "t_{0.975, n−1} · sd/√n), and the sample standard deviation sd; a group with one "
       "case shows its value (n = 1, no interval).\n\n";
  s += group_table(in.groups) + "\n";
  s += "## Rate sensitivity\n\n" + rate_ensemble_table(in.rate_ensembles) +
       rate_table(in.rates) + "\n";
  s += "## Per-case results\n\n" + metrics_table(in.cases) + "\n";
  s += "## Figures\n\n";
  for (const auto& e : in.extra_figures) {
    const auto bar = e.find('|');
    s += fmt::format("![{0}]({1})\n\n{0}\n\n", e.substr(0, bar), e.substr(bar + 1));
  }
  for (const auto& f : in.figures) s += fmt::format("![{0}]({1})\n\n{0}\n\n", f.caption, f.png);
  s += "## Wall time\n\n" + timing_table(in.cases) + "\n";
  s += fmt::format("Machine: {}.\n\n", in.machine);
  s += "## Definitions\n\n";
  s += fmt::format(
      "- Compression positive; stresses in Pa; strains as fractions. q/p = (σ1−σ2)/(σ1+σ2).\n"
      "- peak X: largest value over the shear; residual X: mean over the last {:.0f} % of "
      "the axial strain reached.\n"
      "- stiffness_q_pa: secant slope of q = (σ1−σ2)/2 against ε_a from the start of shear "
      "to ε_a = {} (Pa).\n"
      "- max_contraction: largest ε_v; eps_at_max_contraction: the ε_a where it occurs "
      "(contraction–dilation transition).\n"
      "- dilation_rate: −dε_v/dε_a, least-squares slope over the last {:.0f} % of strain.\n"
      "- mb_plateau: mean of the `m_b` column (paper's normalisation [15]) over the last "
      "{:.0f} % of strain; mb_plateau_rel_std: its standard deviation / mean; "
      "mb_rise_strain: first ε_a where m_b reaches {:.0f} % of the plateau.\n"
      "- final_rotation_mobility: last value of sqrt(ΣΔθ²/N_p) (rad).\n"
      "- coordination_initial: first sample of the shear stage; coordination_residual: "
      "residual mean.\n"
      "- solid_fraction_initial: grain area / cell area at the end of consolidation; final: "
      "φ0/(1−ε_v).\n"
      "- psi6_local_initial, psi6_global_initial: hexatic bond order of the contact network "
      "of the consolidated sample (docs/method.md, section 15).\n"
      "- sff_rms: RMS of q/p − ½(a_c+a_n+a_t) over the shear; sff_rel = sff_rms / peak q/p "
      "(claim 7 tolerance {}).\n"
      "- Claim 8 thresholds: discs' M_b ≤ {} × smallest irregular plateau; rise strain "
      "within ×/÷{} of eps_at_max_contraction; plateau std/mean ≤ {}.\n"
      "- Claims 5 and 6 use the irregular cases only, as the paper's Fig. 4.\n"
      "- Statistics: sd with n − 1; 95 % confidence interval of a mean: Student "
      "t-interval mean ± t_(0.975, n−1)·sd/√n; of a slope: least squares, ± "
      "t_(0.975, n−2)·se(slope); of a difference of two means (claim 2): Welch's interval "
      "(Welch–Satterthwaite dof). The t quantiles are computed from the t distribution "
      "(regularised incomplete beta function). Odd / even halves: the cases with odd and "
      "with even seeds. Ensemble figures: curves resampled onto a common ε_a grid (the range "
      "every seed reached), mean and ± one standard error sd/√n.\n",
      100 * mo.residual_fraction, mo.stiffness_strain, 100 * mo.residual_fraction,
      100 * mo.plateau_fraction, 100 * mo.rise_level, co.sff_tolerance,
      co.disc_mb_tolerance, co.rise_factor, co.plateau_rel_std);
  return s;
}

}  // namespace fdem::study
