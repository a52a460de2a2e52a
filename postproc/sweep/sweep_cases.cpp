#include "postproc/sweep/sweep_cases.h"

#include "core/csv_table.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace fdem::sweep {

const std::vector<std::string>& sweep_metrics() {
  static const std::vector<std::string> names{"peak_qp",     "post_peak_qp", "max_contraction",
                                              "final_eps_v", "mb_plateau",   "peak_ac"};
  return names;
}

bool same_value(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

std::vector<SweepCase> read_sweep_csv(const std::string& path) {
  const CsvTextTable t = read_csv_text(path);
  const auto col = [&](const char* name) { return t.column(name); };
  const std::size_t knob = col("knob"), value = col("value"), d3 = col("d3"), seed = col("seed"),
                    n = col("n_grains"), steps = col("steps"), wall = col("wall_s"), status = col("status");
  std::vector<std::size_t> metric;
  for (const auto& m : sweep_metrics()) metric.push_back(t.column(m));
  std::vector<SweepCase> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& f = t.rows[r];
    const int line = t.lines[r];
    const auto number = [&](std::size_t c, bool allow_non_finite) {
      double v = 0;
      if (!parse_csv_number(f[c], v, allow_non_finite))
        throw std::runtime_error(fmt::format("{}:{}: column '{}': '{}' is not a number", path, line, t.header[c], f[c]));
      return v;
    };
    SweepCase c;
    c.knob = f[knob];
    c.value_text = f[value];
    c.value = number(value, false);
    c.d3 = number(d3, false);
    c.seed = static_cast<int>(number(seed, false));
    c.n_grains = static_cast<int>(number(n, false));
    c.steps = static_cast<long long>(number(steps, false));
    c.wall_s = number(wall, true);
    for (std::size_t k = 0; k < metric.size(); ++k) c.metric[sweep_metrics()[k]] = number(metric[k], true);
    c.status = f[status];
    c.line = line;
    if (!out.empty() && c.knob != out.front().knob)
      throw std::runtime_error(fmt::format("{}:{}: knob '{}' in a file of knob '{}'", path, line, c.knob, out.front().knob));
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace fdem::sweep
