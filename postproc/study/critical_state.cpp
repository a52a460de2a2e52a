#include "postproc/study/critical_state.h"

#include "postproc/study/curve_metrics.h"

#include <cmath>
#include <stdexcept>

namespace fdem::study {

CriticalStateEstimate estimate_critical_state(const std::vector<double>& eps_a, const std::vector<double>& eps_v,
                                              const std::vector<double>& q_over_p, const std::vector<double>& p,
                                              const CriticalStateCriteria& c) {
  if (eps_v.size() != eps_a.size() || q_over_p.size() != eps_a.size() || p.size() != eps_a.size())
    throw std::invalid_argument("estimate_critical_state: columns of different lengths");
  CriticalStateEstimate e;
  if (eps_a.empty() || eps_a.back() - eps_a.front() < c.window) return e;
  // The tail window counts in fractions of the strain range: the last `window` of it.
  // (1 + 1e-9: the window's first row counts even where the fraction rounds past it.)
  const double fraction = c.window / (eps_a.back() - eps_a.front()) * (1 + 1e-9);
  const IndexRange w = tail_window(eps_a, fraction);
  e.rows = static_cast<int>(w.end - w.begin);
  if (e.rows < 3) {
    e.rows = 0;
    return e;
  }
  e.eps_to = eps_a.back();
  e.eps_from = eps_a[w.begin];
  e.dilatancy = tail_slope(eps_a, eps_v, fraction);
  e.stress_ratio_rate = tail_slope(eps_a, q_over_p, fraction);
  e.q_over_p = tail_mean(eps_a, q_over_p, fraction);
  e.p = tail_mean(eps_a, p, fraction);
  e.eps_v = tail_mean(eps_a, eps_v, fraction);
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

}  // namespace fdem::study
