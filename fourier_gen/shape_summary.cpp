#include "fourier_gen/shape_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdem {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) throw std::invalid_argument("quantile: no values");
  std::sort(values.begin(), values.end());
  const double at = q * (values.size() - 1);
  const std::size_t k = static_cast<std::size_t>(std::floor(at));
  if (k + 1 >= values.size()) return values.back();
  return values[k] + (at - k) * (values[k + 1] - values[k]);
}

IndexSummary summarise(const std::vector<double>& values) {
  IndexSummary s;
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / values.size();
  double ss = 0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.std = values.size() > 1 ? std::sqrt(ss / (values.size() - 1)) : 0.0;
  s.q10 = quantile(values, 0.1);
  s.q50 = quantile(values, 0.5);
  s.q90 = quantile(values, 0.9);
  return s;
}

std::vector<IndexSummary> summarise(const std::vector<ShapeIndices>& grains) {
  if (grains.empty()) throw std::invalid_argument("shape summary: no grains");
  const std::size_t m = shape_index_names().size();
  std::vector<std::vector<double>> columns(m);
  for (const ShapeIndices& g : grains) {
    const std::vector<double> v = shape_index_values(g);
    for (std::size_t k = 0; k < m; ++k) columns[k].push_back(v[k]);
  }
  std::vector<IndexSummary> out;
  for (const auto& c : columns) out.push_back(summarise(c));
  return out;
}

std::string shape_summary_text(const std::vector<ShapeIndices>& grains) {
  const std::vector<IndexSummary> s = summarise(grains);
  std::string text = fmt::format("shape indices of {} grains (mean ± sd; 10 %, 50 %, 90 % quantiles):\n", grains.size());
  for (std::size_t k = 0; k < s.size(); ++k)
    text += fmt::format("  {:<12} {:.4f} ± {:.4f}  [{:.4f}, {:.4f}, {:.4f}]\n", shape_index_names()[k], s[k].mean,
                        s[k].std, s[k].q10, s[k].q50, s[k].q90);
  return text;
}

nlohmann::json shape_summary_json(const std::vector<ShapeIndices>& grains) {
  const std::vector<IndexSummary> s = summarise(grains);
  nlohmann::json j;
  for (std::size_t k = 0; k < s.size(); ++k)
    j[shape_index_names()[k]] = {{"mean", s[k].mean}, {"std", s[k].std}, {"q10", s[k].q10}, {"q50", s[k].q50},
                                 {"q90", s[k].q90}};
  return j;
}

MergedBlobs find_merged_blobs(const std::vector<double>& area, const std::vector<ShapeIndices>& shape,
                              const MergedBlobRule& rule) {
  if (area.size() != shape.size() || area.empty())
    throw std::invalid_argument(fmt::format("find_merged_blobs: {} areas for {} grains", area.size(), shape.size()));
  std::vector<double> solidity;
  for (const ShapeIndices& s : shape) solidity.push_back(s.solidity);
  MergedBlobs m;
  m.median_solidity = quantile(solidity, 0.5);
  m.median_area = quantile(area, 0.5);
  for (std::size_t k = 0; k < area.size(); ++k) {
    const bool merged = solidity[k] < rule.solidity_fraction * m.median_solidity || area[k] > rule.area_factor * m.median_area;
    m.flagged.push_back(merged);
    m.count += merged;
  }
  return m;
}

}  // namespace fdem
