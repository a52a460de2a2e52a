#include "postproc/sweep/equivalence_margin.h"

#include "core/csv_table.h"
#include "postproc/study/ensemble_stats.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace fdem::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Step {
  double size = kNaN;  // NaN: no resolved difference
  double to = 0;
};

// Per D3, the smallest resolved difference of one metric to another D3 value.
std::map<double, Step> smallest_resolved_steps(const std::map<double, std::vector<double>>& by_d3) {
  std::map<double, Step> steps;
  for (const auto& [d3, values] : by_d3) {
    Step& best = steps[d3];
    for (const auto& [other, other_values] : by_d3) {
      if (other == d3) continue;
      const auto d = study::welch_difference(other_values, values);
      if (std::isnan(d.low) || (d.low <= 0 && d.high >= 0)) continue;
      if (std::isnan(best.size) || std::abs(d.difference) < best.size) best = {std::abs(d.difference), other};
    }
  }
  return steps;
}

// "study_2000/study_summary.csv": the ensembles' summaries share their file name.
std::string folder_and_name(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path().filename() / p.filename()).string();
}

std::string step_text(const Step& s) {
  return std::isnan(s.size) ? "none resolved" : fmt::format("{:.4f} (→ {:g})", s.size, s.to);
}

}  // namespace

MetricMargins Margin::at(double d3) const {
  for (const auto& [d, m] : by_d3) {
    if (std::abs(d - d3) > 1e-9) continue;
    if (std::isnan(m.peak) || std::isnan(m.post_peak))
      throw std::runtime_error(fmt::format("no margin at D3 = {:g}: the study resolves no difference of its {} from "
                                           "another D3 ({})",
                                           d3, std::isnan(m.peak) ? "peak q/p" : "post-peak q/p", source));
    return m;
  }
  throw std::runtime_error(fmt::format("no margin at D3 = {:g}: the study has no cases at that D3 ({})", d3, source));
}

Margin margin_from_study(const std::string& summary_csv, double fraction, const std::string& role) {
  const CsvTextTable t = read_csv_text(summary_csv);
  const std::size_t c_role = t.column("role"), c_d3 = t.column("d3"), c_peak = t.column("peak_qp"),
                    c_post = t.column("residual_qp");
  std::map<double, std::vector<double>> peak, post;
  int cases = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    if (row[c_role] != role) continue;
    double d3 = 0, p = 0, q = 0;
    for (const auto& [field, value, name] :
         {std::tuple{c_d3, &d3, "d3"}, std::tuple{c_peak, &p, "peak_qp"}, std::tuple{c_post, &q, "residual_qp"}})
      if (!parse_csv_number(row[field], *value, true))
        throw std::runtime_error(fmt::format("{}:{}: column '{}': '{}' is not a number", summary_csv, t.lines[r],
                                             name, row[field]));
    if (!std::isnan(p)) peak[d3].push_back(p);
    if (!std::isnan(q)) post[d3].push_back(q);
    ++cases;
  }
  const auto sp = smallest_resolved_steps(peak), sq = smallest_resolved_steps(post);
  for (const auto& [steps, name] : {std::pair{&sp, "peak_qp"}, std::pair{&sq, "residual_qp"}}) {
    bool any = false;
    for (const auto& [d3, s] : *steps) any = any || !std::isnan(s.size);
    if (!any)
      throw std::runtime_error(fmt::format("{}: no difference of {} between two D3 values is resolved over the {} "
                                           "cases of role '{}': no margin can be taken from it",
                                           summary_csv, name, cases, role));
  }
  Margin m;
  std::string per_d3;
  for (const auto& [d3, s] : sp) {
    const Step q = sq.count(d3) ? sq.at(d3) : Step{};
    m.by_d3[d3] = {fraction * s.size, fraction * q.size};
    per_d3 += fmt::format("{}D3 {:g}: peak {}, post-peak {}", per_d3.empty() ? "" : "; ", d3, step_text(s),
                          step_text(q));
  }
  m.source = fmt::format(
      "{:g} × the smallest difference between that D3 and another that the study resolves (Welch 95 % interval "
      "excluding 0), {}; {} cases of {}",
      fraction, per_d3, cases, folder_and_name(summary_csv));
  return m;
}

Margin margin_from_studies(const std::vector<std::string>& summary_csvs, double fraction, const std::string& role) {
  if (summary_csvs.empty()) throw std::invalid_argument("margin_from_studies: no study summary given");
  Margin smallest;
  for (const auto& csv : summary_csvs) {
    const Margin m = margin_from_study(csv, fraction, role);
    for (const auto& [d3, mm] : m.by_d3) {
      auto [it, first] = smallest.by_d3.try_emplace(d3, mm);
      if (first) continue;
      // fmin takes the number over a NaN: a D3 unresolved in one study keeps another's margin.
      it->second.peak = std::fmin(it->second.peak, mm.peak);
      it->second.post_peak = std::fmin(it->second.post_peak, mm.post_peak);
    }
    smallest.source += (smallest.source.empty() ? "" : "; and ") + m.source;
  }
  if (summary_csvs.size() > 1) smallest.source = "the smallest at each D3 of the studies' margins: " + smallest.source;
  return smallest;
}

}  // namespace fdem::sweep
