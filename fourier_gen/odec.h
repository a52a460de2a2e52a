#pragma once
// ODEC (Ferellec & McDowell 2008, 2D form of Mollon's Packing2D): fill a grain contour
// with overlapping circles (docs/method.md §6).
#include <cstdint>
#include <string>
#include <vector>

#include "core/circle.h"
#include "core/polygon.h"

namespace fdem {

// Parameters relative to the grain's mean radius r0. The defaults are the project's
// recommended trade-off (bench/bench_shapes.sh: D3 = 0.12 grains).
struct OdecParams {
  double d_min = 0.015; // covered-band width added to R when marking contour points (× r0)
  double r_min = 0.05;  // smallest circle kept (× r0)
  double p_max = 0.0;   // stop when the uncovered fraction of contour points <= p_max
  std::uint64_t seed = 0;  // breaks ties between equal radii (e.g. every point of a disc)
};

struct OdecQuality {
  int n_circles = 0;
  double coverage = 0.0;       // area(union ∩ polygon) / area(polygon)
  double outside_area = 0.0;   // area(union \ polygon) / area(polygon)
  double hausdorff = 0.0;      // Hausdorff(contour, union boundary) / r0
  double max_protrusion = 0.0; // largest distance of a union point outside the contour / r0
};

// Throws std::invalid_argument naming the parameter if a value is out of range
// (d_min, r_min >= 0 and finite; 0 <= p_max < 1).
void check_odec_params(const OdecParams& p);

// Circles in the contour's frame. The contour must be simple and counter-clockwise,
// with no two consecutive vertices equal (std::invalid_argument otherwise). Every circle
// is checked to lie inside the contour (std::runtime_error if one does not).
// Deterministic for a given seed.
std::vector<Circle> odec_cluster(const Polygon& contour, double r0, const OdecParams& p = {});

// Resolution of the quality measures (× r0); see odec_quality.cpp for the method.
struct QualityResolution {
  double scanline = 1e-3;  // spacing of the horizontal scanlines for the areas
  double sample = 5e-3;    // arc-length spacing of boundary samples for the distances
};
OdecQuality odec_quality(const Polygon& contour, double r0, const std::vector<Circle>& circles,
                         const QualityResolution& res = {});

// ODEC circles are inscribed: outside_area and max_protrusion are 0 up to round-off
// (the scanline area error concerns the covered area, not the outside one). Above this
// tolerance a cluster is refused.
constexpr double kOdecOutsideTolerance = 1e-6;

// Throws std::runtime_error "what: the ODEC circles leave the contour (...)" if the
// quality report says circles stick out of the contour (fourier_gen cluster refuses
// such a cluster and writes nothing).
void require_circles_inside(const OdecQuality& q, const std::string& what);

// How far a contour departs from a disc: half the range of its vertices' distances from
// the frame origin (the grain's centroid), over r0. An ellipse of semi-axes a > b gives
// (a − b)/(2 r0); a disc 0.
double shape_departure(const Polygon& contour, double r0);

// The share of a grain's shape its circles lose: the Hausdorff distance between the
// contour and the union of the circles (q.hausdorff, × r0) over shape_departure. Above 1
// the circles are further from the grain than the grain is from a disc: whatever the
// grain's shape does to the results, this cluster cannot show it. 0 for a disc (a
// departure below kDiscDeparture), which one circle represents exactly.
constexpr double kDiscDeparture = 1e-3;
double shape_loss(const OdecQuality& q, double departure);

// The least a grain's cluster must keep of its shape: fourier_gen pack bounds the shape
// loss (--max-shape-loss), cluster the area coverage (--min-coverage) and, if asked, the
// loss. A contour of few vertices has few ODEC contour points, its edge midpoints: a
// 10-vertex star got 5 circles covering a fifth of it at a shape loss of 0.85. The loss
// is no default of cluster because q.hausdorff also measures the boundary of a pocket
// the circles leave uncovered inside the grain, far from its contour: the traced
// outline of a D3 = 0.12 grain, 98 % covered by 32 circles whose union misses a spot
// 0.6 r0 deep, has a loss of 2.9 (its contour is 0.03 r0 from the circles).
struct ShapeKeeping {
  double max_shape_loss = 1.0;  // refused above; 0: not checked
  double min_coverage = 0.0;    // refused below; 0: not checked
};

// Returns shape_loss(q, departure), or throws std::runtime_error "WHAT keeps too little
// of its shape in N ODEC circles: ..." with the coverage (when it is checked), the
// Hausdorff distance, the departure, the loss, each limit exceeded with its option, the
// ODEC parameters to lower for more circles, then `advice` if not empty.
double require_shape_kept(const OdecQuality& q, double departure, const ShapeKeeping& limits, const OdecParams& p,
                          const std::string& what, const std::string& advice = "");

}  // namespace fdem
