#include "postproc/sweep/equivalence_margin.h"

#include "core/csv_table.h"
#include "postproc/study/ensemble_stats.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace fdem::sweep {
namespace {

struct Step {
  double size = std::numeric_limits<double>::infinity();
  double from = 0, to = 0;
};

// The smallest resolved step of one metric between adjacent D3 values.
Step smallest_resolved_step(const std::map<double, std::vector<double>>& by_d3) {
  Step best;
  for (auto next = by_d3.begin(), here = next++; next != by_d3.end(); ++here, ++next) {
    const auto d = study::welch_difference(next->second, here->second);
    if (std::isnan(d.low) || (d.low <= 0 && d.high >= 0)) continue;
    if (std::abs(d.difference) < best.size) best = {std::abs(d.difference), here->first, next->first};
  }
  return best;
}

}  // namespace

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
  const Step sp = smallest_resolved_step(peak), sq = smallest_resolved_step(post);
  for (const auto& [step, name] : {std::pair{sp, "peak_qp"}, std::pair{sq, "residual_qp"}})
    if (std::isinf(step.size))
      throw std::runtime_error(fmt::format("{}: no step of {} between adjacent D3 values is resolved over the {} "
                                           "cases of role '{}': no margin can be taken from it",
                                           summary_csv, name, cases, role));
  Margin m;
  m.peak = fraction * sp.size;
  m.post_peak = fraction * sq.size;
  m.source = fmt::format(
      "{:g} × the smallest step between adjacent D3 values that the study resolves (Welch 95 % interval "
      "excluding 0): peak q/p {:.4f} (D3 {:g} → {:g}), post-peak q/p {:.4f} (D3 {:g} → {:g}); {} cases of {}",
      fraction, sp.size, sp.from, sp.to, sq.size, sq.from, sq.to, cases,
      std::filesystem::path(summary_csv).filename().string());
  return m;
}

}  // namespace fdem::sweep
