#pragma once
// ODEC (Ferellec & McDowell 2008, 2D form of Mollon's Packing2D): fill a grain contour
// with overlapping circles (equations.md "Sample").
#include "core/polygon.h"

#include <cstdint>
#include <vector>

namespace fdem {

struct Circle {
  Vec2 c{0, 0};
  double r = 0.0;
};

// Parameters relative to the grain's mean radius r0.
struct OdecParams {
  double d_min = 0.0;   // covered-band width added to R when marking contour points (× r0)
  double r_min = 0.0;   // smallest circle kept (× r0)
  double p_max = 0.0;   // stop when the uncovered fraction of contour points <= p_max
  std::uint64_t seed = 0;
};

struct OdecQuality {
  int n_circles = 0;
  double coverage = 0.0;        // area(union ∩ polygon) / area(polygon)
  double outside_area = 0.0;    // area(union \ polygon) / area(polygon)
  double hausdorff = 0.0;       // Hausdorff(contour, union boundary) / r0
};

// Circles in the contour's frame. Deterministic for a given seed.
std::vector<Circle> odec_cluster(const Polygon& contour, double r0, const OdecParams& p);

// Quality measures; how each is measured (and its resolution) is documented in odec.cpp.
OdecQuality odec_quality(const Polygon& contour, double r0, const std::vector<Circle>& circles);

}  // namespace fdem
