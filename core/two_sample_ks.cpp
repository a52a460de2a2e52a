#include "core/two_sample_ks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdem {

double kolmogorov_q(double lambda) {
  if (lambda < 0.2) return 1.0;  // the series converges slowly there, and Q is 1 to 1e-9
  double sum = 0, sign = 1;
  for (int k = 1; k <= 100; ++k) {
    const double term = sign * std::exp(-2.0 * k * k * lambda * lambda);
    sum += term;
    if (std::abs(term) < 1e-16 * std::abs(sum)) break;
    sign = -sign;
  }
  return std::clamp(2 * sum, 0.0, 1.0);
}

KsResult two_sample_ks(std::vector<double> a, std::vector<double> b) {
  const auto drop_nan = [](std::vector<double>& v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
    std::sort(v.begin(), v.end());
  };
  drop_nan(a);
  drop_nan(b);
  if (a.empty() || b.empty()) throw std::invalid_argument("two_sample_ks: a sample without values");
  KsResult r;
  r.n = static_cast<int>(a.size());
  r.m = static_cast<int>(b.size());
  // Walk both sorted samples; at every distinct value both distribution functions step.
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] == x) ++i;
    while (j < b.size() && b[j] == x) ++j;
    r.statistic = std::max(r.statistic, std::abs(double(i) / r.n - double(j) / r.m));
  }
  const double ne = double(r.n) * r.m / (r.n + r.m), s = std::sqrt(ne);
  r.p_value = kolmogorov_q((s + 0.12 + 0.11 / s) * r.statistic);
  return r;
}

}  // namespace fdem
