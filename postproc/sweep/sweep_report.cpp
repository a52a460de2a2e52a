#include "postproc/sweep/sweep_report.h"

#include "core/atomic_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace fdem::sweep {
namespace {

std::string mean_sd(const study::SampleStats& s, int digits) {
  if (s.n == 0) return "—";
  if (s.n == 1 || std::isnan(s.sd)) return fmt::format("{:.{}f}", s.mean, digits);
  return fmt::format("{:.{}f} ± {:.{}f}", s.mean, digits, s.sd, digits);
}

// The error with its 95 % t-interval, which the verdicts judge (sweep_summary.h).
std::string error_text(const study::SampleStats& e) {
  if (e.n == 0) return "—";
  if (std::isnan(e.half_width)) return fmt::format("{:+.4f}", e.mean);
  return fmt::format("{:+.4f} [{:+.4f}, {:+.4f}]", e.mean, e.low, e.high);
}

std::string mean_only(const study::SampleStats& s, const char* format) {
  return s.n == 0 ? "—" : fmt::format(fmt::runtime(format), s.mean);
}

std::string failures_text(const SweepPoint& p) {
  if (p.failures.empty()) return "ok";
  std::string out;
  for (const auto& [status, n] : p.failures)
    out += fmt::format("{}{} ({} of {})", out.empty() ? "" : "; ", status, n, p.n_cases);
  return out;
}

double summed_cost(const std::vector<SweepPoint>& points, double value) {
  double sum = 0;
  for (const auto& p : points)
    if (same_value(p.value, value)) sum += p.cost_per_strain;
  return sum;
}

}  // namespace

std::string sweep_markdown(const SweepLabels& labels, const std::vector<SweepPoint>& points,
                           const Margin& margin, const Knee* knee) {
  const double reference = std::stod(labels.reference_text), def = std::stod(labels.default_text);
  std::string out = fmt::format(
      "| D3 | {} | seeds ok | peak q/p | post-peak q/p | error peak | error post-peak | max contraction | "
      "final ε_v | M_b plateau | peak a_c | shear {} per unit strain | status |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      labels.knob, cost_unit(labels.cost));
  for (const auto& p : points) {
    std::string name = p.value_text;
    if (same_value(p.value, def)) name += " (default)";
    if (same_value(p.value, reference)) name += " (reference)";
    out += fmt::format("| {} | {} | {} of {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", p.d3, name,
                       p.n_ok, p.n_cases, mean_sd(p.stats.at("peak_qp"), 3), mean_sd(p.stats.at("post_peak_qp"), 3),
                       error_text(p.error.at("peak_qp")), error_text(p.error.at("post_peak_qp")),
                       mean_only(p.stats.at("max_contraction"), "{:.5f}"), mean_only(p.stats.at("final_eps_v"), "{:.4f}"),
                       mean_only(p.stats.at("mb_plateau"), "{:.3f}"), mean_only(p.stats.at("peak_ac"), "{:.3f}"),
                       std::isnan(p.cost_per_strain) ? "—" : fmt::format("{:.0f}", p.cost_per_strain),
                       failures_text(p));
  }
  out += "\nErrors: mean [95 % t-interval] of the difference to the reference";
  out += labels.paired ? " case of the same seed (same packing).\n"
             : " (difference of seed means: the values do not share packings).\n";
  if (!margin.empty()) {
    std::string per_d3;
    std::set<double> shown;
    for (const auto& p : points) {
      if (!shown.insert(p.d3).second) continue;
      const MetricMargins m = margin.at(p.d3);
      per_d3 += fmt::format("{}D3 {:g}: ±{:.4f} peak, ±{:.4f} post-peak q/p", per_d3.empty() ? "" : "; ", p.d3,
                            m.peak, m.post_peak);
    }
    out += fmt::format("Margin: {} ({}). A value qualifies when, at every D3, both intervals lie inside its "
                       "margins.\n",
                       per_d3, margin.source);
  }
  if (!knee) return out;
  if (!knee->value_text) {
    out += "\n**Knee: none qualifies**, not even the reference (why: below).\n";
  } else {
    const double def_cost = summed_cost(points, def), ref_cost = summed_cost(points, reference);
    out += fmt::format("\n**Knee: {}** ({:.0f} {} per unit strain over the D3 values; the reference costs {:.1f}× "
                       "that).\n",
                       *knee->value_text, knee->cost, cost_unit(labels.cost), ref_cost / knee->cost);
    const DefaultDecision d = decide_default(points, margin, *knee, def);
    if (!d.moves)
      out += fmt::format("**Default: {} stays** ({}).\n", labels.default_text, d.reason);
    else
      out += fmt::format("**Default: {} → {}** ({}; the shear becomes {:.2f}× {}).\n", labels.default_text,
                         *knee->value_text, d.reason,
                         def_cost >= knee->cost ? def_cost / knee->cost : knee->cost / def_cost,
                         def_cost >= knee->cost ? "faster" : "slower");
  }
  if (!knee->rejected.empty()) {
    out += "Values that do not qualify:\n";
    for (const auto& r : knee->rejected) out += fmt::format("- {}\n", r);
  }
  return out;
}

void write_chart_data(const std::vector<SweepPoint>& points, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::map<double, std::vector<const SweepPoint*>> by_d3;
  std::string failed;
  for (const auto& p : points) {
    if (p.n_ok > 0 && p.error.at("peak_qp").n > 0) by_d3[p.d3].push_back(&p);
    for (const auto& [status, n] : p.failures) failed += fmt::format("{}: {} (d3 {})\n", p.value_text, status, p.d3);
  }
  for (auto& [d3, list] : by_d3) {
    std::sort(list.begin(), list.end(),
              [](const SweepPoint* a, const SweepPoint* b) { return a->cost_per_strain < b->cost_per_strain; });
    write_file_atomically(fmt::format("{}/d3_{}.dat", dir, d3), [&](std::ostream& o) {
      for (const SweepPoint* p : list) {
        const auto sd = [](const study::SampleStats& s) { return std::isnan(s.sd) ? 0.0 : s.sd; };
        o << fmt::format("{:g} {:g} {:g} {:g} {:g} {}\n", p->cost_per_strain, p->error.at("peak_qp").mean,
                         sd(p->stats.at("peak_qp")), p->error.at("post_peak_qp").mean,
                         sd(p->stats.at("post_peak_qp")), p->value_text);
      }
    });
  }
  if (!failed.empty()) write_file_atomically(dir + "/failed.txt", [&](std::ostream& o) { o << failed; });
}

}  // namespace fdem::sweep
