#pragma once
// Scalar features of one sampled curve y(x) (x = axial strain, increasing). These are
// the building blocks of the per-case metrics; NaN samples are skipped everywhere and
// a feature that cannot be computed (no samples in its window) is NaN, never a guess.
#include <cstddef>
#include <vector>

namespace fdem::study {

using Series = std::vector<double>;

// Largest finite y (NaN if none).
double peak(const Series& y);

// x at the largest finite y (first one if tied).
double x_at_peak(const Series& x, const Series& y);

// Indices of the samples with x >= x_last - fraction * (x_last - x_first): "the last
// 20 % of strain" for fraction = 0.2. Half-open index range [begin, end).
struct IndexRange {
  std::size_t begin = 0, end = 0;
};
IndexRange tail_window(const Series& x, double fraction);

// Mean of y over the tail window (residual values, plateaus).
double tail_mean(const Series& x, const Series& y, double fraction);

// Sample standard deviation of y over the tail window (how steady a plateau is).
double tail_stddev(const Series& x, const Series& y, double fraction);

// Least-squares slope dy/dx over the tail window (final dilation rate).
double tail_slope(const Series& x, const Series& y, double fraction);

// Linear interpolation of y at x0 (NaN outside [x_first, x_last]).
double interpolate_at(const Series& x, const Series& y, double x0);

// Secant slope (y(x_ref) - y(x_first)) / (x_ref - x_first) (initial stiffness).
double secant_slope(const Series& x, const Series& y, double x_ref);

// First x at which y reaches `level` (linear interpolation between samples); NaN if never.
double first_crossing(const Series& x, const Series& y, double level);

// Last finite value.
double last_value(const Series& y);

// Root mean square of (a - b) over samples where both are finite.
double rms_difference(const Series& a, const Series& b);

}  // namespace fdem::study
