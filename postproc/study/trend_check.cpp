#include "postproc/study/trend_check.h"

#include "postproc/study/ensemble_stats.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fdem::study {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::holds: return "holds";
    case Verdict::does_not_hold: return "does not hold";
    case Verdict::not_tested: return "not tested";
    case Verdict::not_resolved: return "not resolved at this ensemble size";
  }
  return "?";
}

Verdict combine(const std::vector<Verdict>& parts) {
  if (parts.empty()) return Verdict::not_tested;
  if (std::count(parts.begin(), parts.end(), Verdict::does_not_hold) > 0)
    return Verdict::does_not_hold;
  if (std::count(parts.begin(), parts.end(), Verdict::not_resolved) > 0)
    return Verdict::not_resolved;
  if (std::count(parts.begin(), parts.end(), Verdict::not_tested) > 0)
    return Verdict::not_tested;
  return Verdict::holds;
}

std::string fmt_num(double v) {
  if (!std::isfinite(v)) return "n/a";
  return fmt::format("{:.3g}", v);
}

SlopeCheck check_slope(const std::vector<TrendPoint>& points, int direction) {
  std::vector<double> x, y;
  // Mean per D3 (in D3 order) for the report.
  std::vector<std::pair<double, std::vector<double>>> per_d3;
  for (const auto& p : points) {
    if (!std::isfinite(p.value)) continue;
    x.push_back(p.d3);
    y.push_back(p.value);
    auto it = std::find_if(per_d3.begin(), per_d3.end(),
                           [&](const auto& e) { return std::fabs(e.first - p.d3) < 1e-9; });
    if (it == per_d3.end()) per_d3.push_back({p.d3, {p.value}});
    else it->second.push_back(p.value);
  }
  std::sort(per_d3.begin(), per_d3.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string means;
  for (const auto& [d3, v] : per_d3)
    means += fmt::format("{}D3={}: {}", means.empty() ? "" : ", ", d3,
                         fmt_num(sample_stats(v).mean));
  const SlopeFit f = fit_slope(x, y);
  SlopeCheck r;
  r.n = f.n;
  r.dof = f.dof;
  r.slope = f.slope;
  r.low = f.low;
  r.high = f.high;
  if (per_d3.size() < 2 || f.n < 3) {
    r.brief = "too few cases";
    r.detail = fmt::format("fewer than 3 cases or a single D3 ({})", means);
    return r;
  }
  r.verdict = sign_verdict(f.low, f.high, direction);
  r.brief = fmt::format("slope {} [{}, {}]", fmt_num(f.slope), fmt_num(f.low), fmt_num(f.high));
  r.detail = fmt::format("{} per unit D3 (claimed {}; 95 % t-interval, n = {}, {} dof); mean "
                         "per D3: {}",
                         r.brief, direction > 0 ? "> 0" : "< 0", f.n, f.dof, means);
  return r;
}

}  // namespace fdem::study
