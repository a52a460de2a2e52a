#include "postproc/study/ensemble_curves.h"

#include "postproc/study/ensemble_stats.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdem::study {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> resample(const std::vector<double>& x, const std::vector<double>& y,
                             const std::vector<double>& grid) {
  std::vector<double> out(grid.size(), kNaN);
  const std::size_t n = std::min(x.size(), y.size());
  if (n == 0) return out;
  std::size_t i = 0;  // x[i] ≤ g < x[i + 1] for increasing g
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const double g = grid[k];
    if (!(g >= x[0] && g <= x[n - 1])) continue;
    while (i + 1 < n && x[i + 1] <= g) ++i;
    if (i + 1 >= n || x[i] == g) {  // on a sample
      out[k] = y[i];
      continue;
    }
    const double t = (g - x[i]) / (x[i + 1] - x[i]);
    out[k] = y[i] + t * (y[i + 1] - y[i]);  // NaN if either neighbour is NaN
  }
  return out;
}

CsvColumns mean_curves(const std::vector<const StudyCase*>& cases,
                       const std::vector<std::string>& columns, int points) {
  CsvColumns t;
  t.path = "mean curves";
  t.names = {"eps_a", "n"};
  std::vector<std::string> cols;
  for (const auto& c : columns) {
    bool all = !cases.empty();
    for (const StudyCase* s : cases) all = all && s->shear.has(c);
    if (all) cols.push_back(c);
  }
  for (const auto& c : cols) {
    t.names.push_back(c);
    t.names.push_back(c + "_se");
  }
  t.values.assign(t.names.size(), {});
  if (cases.empty() || points < 2) return t;
  double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
  for (const StudyCase* s : cases) {
    const auto& e = s->shear.col("eps_a");
    if (e.empty()) return t;
    lo = std::max(lo, e.front());
    hi = std::min(hi, e.back());
  }
  if (!(hi > lo)) return t;
  std::vector<double> grid(points);
  for (int k = 0; k < points; ++k) grid[k] = lo + (hi - lo) * k / (points - 1);
  grid.back() = hi;
  t.values[0] = grid;
  t.values[1].assign(points, double(cases.size()));
  for (std::size_t j = 0; j < cols.size(); ++j) {
    std::vector<std::vector<double>> per_case;
    for (const StudyCase* s : cases)
      per_case.push_back(resample(s->shear.col("eps_a"), s->shear.col(cols[j]), grid));
    auto& mean = t.values[2 + 2 * j];
    auto& se = t.values[3 + 2 * j];
    for (int k = 0; k < points; ++k) {
      std::vector<double> v;
      for (const auto& pc : per_case) v.push_back(pc[k]);
      const SampleStats st = sample_stats(v);
      mean.push_back(st.mean);
      se.push_back(st.se);
    }
  }
  return t;
}

std::string curves_csv(const CsvColumns& t) {
  std::string s;
  for (std::size_t j = 0; j < t.names.size(); ++j) s += (j ? "," : "") + t.names[j];
  s += "\n";
  for (std::size_t i = 0; i < t.rows(); ++i) {
    for (std::size_t j = 0; j < t.names.size(); ++j) {
      const double v = t.values[j][i];
      s += (j ? "," : "") + (std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string("nan"));
    }
    s += "\n";
  }
  return s;
}

}  // namespace fdem::study
