#include "postproc/study/curve_metrics.h"

#include <cmath>
#include <limits>

namespace fdem::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool finite_pair(const Series& x, const Series& y, std::size_t i) {
  return std::isfinite(x[i]) && std::isfinite(y[i]);
}

}  // namespace

double peak(const Series& y) {
  double best = kNaN;
  for (double v : y)
    if (std::isfinite(v) && !(v <= best)) best = v;
  return best;
}

double x_at_peak(const Series& x, const Series& y) {
  double best = kNaN, at = kNaN;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (finite_pair(x, y, i) && !(y[i] <= best)) {
      best = y[i];
      at = x[i];
    }
  return at;
}

IndexRange tail_window(const Series& x, double fraction) {
  IndexRange r{x.size(), x.size()};
  if (x.empty()) return r;
  const double lo = x.front() + (1.0 - fraction) * (x.back() - x.front());
  std::size_t b = x.size();
  while (b > 0 && x[b - 1] >= lo) --b;
  r.begin = b;
  return r;
}

double tail_mean(const Series& x, const Series& y, double fraction) {
  const auto w = tail_window(x, fraction);
  double sum = 0;
  int n = 0;
  for (std::size_t i = w.begin; i < w.end && i < y.size(); ++i)
    if (std::isfinite(y[i])) {
      sum += y[i];
      ++n;
    }
  return n > 0 ? sum / n : kNaN;
}

double tail_stddev(const Series& x, const Series& y, double fraction) {
  const auto w = tail_window(x, fraction);
  const double m = tail_mean(x, y, fraction);
  double ss = 0;
  int n = 0;
  for (std::size_t i = w.begin; i < w.end && i < y.size(); ++i)
    if (std::isfinite(y[i])) {
      ss += (y[i] - m) * (y[i] - m);
      ++n;
    }
  return n > 1 ? std::sqrt(ss / (n - 1)) : kNaN;
}

double tail_slope(const Series& x, const Series& y, double fraction) {
  const auto w = tail_window(x, fraction);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = w.begin; i < w.end && i < y.size(); ++i)
    if (finite_pair(x, y, i)) {
      sx += x[i];
      sy += y[i];
      sxx += x[i] * x[i];
      sxy += x[i] * y[i];
      ++n;
    }
  const double den = n * sxx - sx * sx;
  return (n >= 2 && den > 0) ? (n * sxy - sx * sy) / den : kNaN;
}

double interpolate_at(const Series& x, const Series& y, double x0) {
  for (std::size_t i = 1; i < x.size() && i < y.size(); ++i) {
    if (!finite_pair(x, y, i - 1) || !finite_pair(x, y, i)) continue;
    if (x[i - 1] <= x0 && x0 <= x[i]) {
      if (x[i] == x[i - 1]) return y[i];
      const double t = (x0 - x[i - 1]) / (x[i] - x[i - 1]);
      return y[i - 1] + t * (y[i] - y[i - 1]);
    }
  }
  return kNaN;
}

double secant_slope(const Series& x, const Series& y, double x_ref) {
  if (x.empty() || y.empty() || !(x_ref > x.front())) return kNaN;
  return (interpolate_at(x, y, x_ref) - y.front()) / (x_ref - x.front());
}

double first_crossing(const Series& x, const Series& y, double level) {
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!finite_pair(x, y, i) || y[i] < level) continue;
    if (i == 0 || !finite_pair(x, y, i - 1) || y[i] == y[i - 1]) return x[i];
    const double t = (level - y[i - 1]) / (y[i] - y[i - 1]);
    return x[i - 1] + t * (x[i] - x[i - 1]);
  }
  return kNaN;
}

double last_value(const Series& y) {
  for (auto it = y.rbegin(); it != y.rend(); ++it)
    if (std::isfinite(*it)) return *it;
  return kNaN;
}

double rms_difference(const Series& a, const Series& b) {
  double ss = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (std::isfinite(a[i]) && std::isfinite(b[i])) {
      ss += (a[i] - b[i]) * (a[i] - b[i]);
      ++n;
    }
  return n > 0 ? std::sqrt(ss / n) : kNaN;
}

}  // namespace fdem::study
