#include "core/critical_state.h"

#include <cmath>
#include <stdexcept>

namespace fdem {

namespace {

// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= x.size();
  my /= y.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : NAN;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

}  // namespace

CriticalStateEstimate estimate_critical_state(const std::vector<double>& eps_a, const std::vector<double>& eps_v,
                                              const std::vector<double>& q_over_p, const std::vector<double>& p,
                                              const CriticalStateCriteria& c) {
  if (eps_v.size() != eps_a.size() || q_over_p.size() != eps_a.size() || p.size() != eps_a.size())
    throw std::invalid_argument("estimate_critical_state: columns of different lengths");
  CriticalStateEstimate e;
  if (eps_a.empty() || eps_a.back() - eps_a.front() < c.window) return e;
  e.eps_to = eps_a.back();
  e.eps_from = e.eps_to - c.window;
  std::vector<double> x, v, r, s;
  for (std::size_t i = 0; i < eps_a.size(); ++i)
    // The window's first row counts even when eps_to - window rounds above it.
    if (eps_a[i] >= e.eps_from - 1e-9 * c.window && std::isfinite(eps_v[i]) && std::isfinite(q_over_p[i]) && std::isfinite(p[i])) {
      x.push_back(eps_a[i]);
      v.push_back(eps_v[i]);
      r.push_back(q_over_p[i]);
      s.push_back(p[i]);
    }
  if (x.size() < 3) return e;
  e.rows = static_cast<int>(x.size());
  e.dilatancy = slope(x, v);
  e.stress_ratio_rate = slope(x, r);
  e.q_over_p = mean(r);
  e.p = mean(s);
  e.eps_v = mean(v);
  e.reached = std::abs(e.dilatancy) < c.max_dilatancy && std::abs(e.stress_ratio_rate) < c.max_stress_ratio_rate;
  return e;
}

double void_ratio(double solid_fraction_initial, double eps_v) {
  const double phi = solid_fraction_initial / (1 - eps_v);
  return (1 - phi) / phi;
}

double stiffness_number(double kn, double p, double diameter, double thickness) {
  return kn / (p * diameter * thickness);
}

}  // namespace fdem
