#include "postproc/study/case_metrics.h"

#include "postproc/study/curve_metrics.h"

#include <cmath>
#include <limits>

namespace fdem::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// An absent column behaves like an all-NaN one, so every feature of it is NaN.
Series column_or_nan(const CsvColumns& t, const char* name) {
  return t.has(name) ? t.col(name) : Series(t.rows(), kNaN);
}

}  // namespace

Series sff_prediction(const CsvColumns& shear) {
  const Series ac = column_or_nan(shear, "a_c"), an = column_or_nan(shear, "a_n"),
               at = column_or_nan(shear, "a_t");
  Series out(ac.size());
  for (std::size_t i = 0; i < ac.size(); ++i) out[i] = 0.5 * (ac[i] + an[i] + at[i]);
  return out;
}

CaseMetrics compute_case_metrics(const CsvColumns& shear, double solid_fraction_initial,
                                 const MetricOptions& opt) {
  const Series& ea = shear.col("eps_a");
  const Series qp = column_or_nan(shear, "q_over_p");
  const Series q = column_or_nan(shear, "q");
  const Series ev = column_or_nan(shear, "eps_v");
  const Series ac = column_or_nan(shear, "a_c"), an = column_or_nan(shear, "a_n"),
               at = column_or_nan(shear, "a_t");
  const Series mb = column_or_nan(shear, "m_b");
  const Series rot = column_or_nan(shear, "rotation_mobility");
  const Series z = column_or_nan(shear, "coordination");
  const Series inertial = column_or_nan(shear, "inertial_number");
  const double rf = opt.residual_fraction;

  CaseMetrics m;
  m.eps_a_reached = last_value(ea);
  m.peak_qp = peak(qp);
  m.eps_at_peak_qp = x_at_peak(ea, qp);
  m.residual_qp = tail_mean(ea, qp, rf);
  m.stiffness_q = secant_slope(ea, q, opt.stiffness_strain);
  m.max_contraction = peak(ev);
  m.eps_at_max_contraction = x_at_peak(ea, ev);
  m.dilation_rate = -tail_slope(ea, ev, rf);
  m.final_eps_v = last_value(ev);
  m.peak_ac = peak(ac);
  m.residual_ac = tail_mean(ea, ac, rf);
  m.peak_an = peak(an);
  m.residual_an = tail_mean(ea, an, rf);
  m.peak_at = peak(at);
  m.residual_at = tail_mean(ea, at, rf);
  m.mb_plateau = tail_mean(ea, mb, opt.plateau_fraction);
  m.mb_plateau_rel_std = tail_stddev(ea, mb, opt.plateau_fraction) / m.mb_plateau;
  m.mb_rise_strain = first_crossing(ea, mb, opt.rise_level * m.mb_plateau);
  m.final_rotation_mobility = last_value(rot);
  m.coordination_initial = z.empty() ? kNaN : z.front();
  m.coordination_residual = tail_mean(ea, z, rf);
  m.solid_fraction_initial = solid_fraction_initial;
  m.solid_fraction_final = solid_fraction_initial / (1.0 - m.final_eps_v);
  m.sff_rms = rms_difference(qp, sff_prediction(shear));
  m.sff_rel = m.sff_rms / m.peak_qp;
  m.inertial_number_mean = tail_mean(ea, inertial, 1.0);
  m.inertial_number_max = peak(inertial);
  const Series psi_l = column_or_nan(shear, "psi6_local"), psi_g = column_or_nan(shear, "psi6_global");
  m.psi6_local_initial = psi_l.empty() ? kNaN : psi_l.front();
  m.psi6_global_initial = psi_g.empty() ? kNaN : psi_g.front();
  const Series sxx = column_or_nan(shear, "sxx");
  std::size_t off = 0, rows = 0;
  for (double s : sxx) {
    if (std::isnan(s)) continue;
    ++rows;
    if (std::abs(s - opt.lateral_stress) > opt.lateral_tolerance * opt.lateral_stress) ++off;
  }
  m.lateral_off_target = rows == 0 ? kNaN : static_cast<double>(off) / static_cast<double>(rows);
  return m;
}

}  // namespace fdem::study
