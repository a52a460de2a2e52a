#pragma once
// Coordinates on a periodic axis of length L (the cell [0, L) of the packing and of the
// DEM box): the one definition of wrapping a position into the cell and of the minimum
// image of a separation. docs/method.md "Periodic cell".
#include <cmath>

namespace fdem {

// x wrapped into [0, L). A value a hair below 0 that would round to exactly L after the
// shift is returned as 0, so the result is always strictly below L. L > 0.
double wrap_periodic(double x, double L);

// The number of whole periods k = round(d/L) (ties to even) that separate d from its
// minimum image. Inline, with the common case |d| <= L/2 (k = 0) decided without the
// rounding call: the per-sphere loops of the DEM styles call it every step.
inline double periods_in(double d, double L) {
  return std::fabs(d) <= 0.5 * L ? 0.0 : std::nearbyint(d / L);
}

// The image of the separation d nearest to zero: d − L·round(d/L), in [−L/2, L/2].
inline double minimum_image(double d, double L) { return d - L * periods_in(d, L); }

}  // namespace fdem
