#pragma once
// The shape indices of a population of grains (core/shape_indices.h) as the reports of
// pack, check and analyze give them, and the merged blobs of a traced image.
#include "core/shape_indices.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace fdem {

// The q-quantile (0..1) of the values, interpolated linearly between order statistics
// (R's type 7). Throws std::invalid_argument for no values.
double quantile(std::vector<double> values, double q);

struct IndexSummary {
  double mean = 0, std = 0, q10 = 0, q50 = 0, q90 = 0;  // std: the sample's (n − 1), 0 for one grain
};
IndexSummary summarise(const std::vector<double>& values);

// One summary per index, in shape_index_names() order.
std::vector<IndexSummary> summarise(const std::vector<ShapeIndices>& grains);

// "shape indices of N grains (mean ± sd; 10 %, 50 %, 90 % quantiles):" and a line per index.
std::string shape_summary_text(const std::vector<ShapeIndices>& grains);

// {"aspect_ratio": {"mean", "std", "q10", "q50", "q90"}, ...}.
nlohmann::json shape_summary_json(const std::vector<ShapeIndices>& grains);

// Grains traced from an image that are likely two or more touching grains taken as one
// outline: solidity below `solidity_fraction` × the population's median solidity (the
// neck between touching grains is a deep concavity: two touching discs have 0.88), or
// an area above `area_factor` × the median area (several grains merged along wide
// contacts). Relative to the population, so that a sand's own angularity is not flagged.
struct MergedBlobRule {
  double solidity_fraction = 0.92;
  double area_factor = 4.0;
};
struct MergedBlobs {
  std::vector<bool> flagged;
  double median_solidity = 0, median_area = 0;
  int count = 0;
};
MergedBlobs find_merged_blobs(const std::vector<double>& area, const std::vector<ShapeIndices>& shape,
                              const MergedBlobRule& rule = {});

}  // namespace fdem
