#pragma once
// The per-case numbers of the study, computed from the shear curves (shear.csv columns).
// Definitions (also printed in docs/study.md):
//  - residual X: mean of X over the last `residual_fraction` (20 %) of the axial strain;
//  - initial stiffness: secant slope of q = (σ1 − σ2)/2 vs ε_a from the start of shear
//    to ε_a = `stiffness_strain` (0.2 %), in Pa;
//  - maximum contraction: max ε_v (compression positive) and the ε_a where it occurs
//    (the contraction–dilation transition);
//  - final dilation rate: −dε_v/dε_a, least squares over the last 20 % of strain;
//  - M_b plateau: mean of m_b over the second half of the strain (`plateau_fraction`);
//    M_b rise strain: first ε_a where m_b reaches `rise_level` (90 %) of that plateau;
//  - stress–force–fabric misfit: RMS over the curve of q/p − ½(a_c + a_n + a_t);
//  - bond order of the consolidated sample: psi6_local / psi6_global of the first row
//    (the state at the start of shear; docs/method.md, section 15);
//  - lateral stress off target: the fraction of rows whose σxx is outside
//    `lateral_stress` ± `lateral_tolerance` (relative), i.e. where the servo did not hold
//    the constant lateral stress of the test.
// A quantity whose columns are missing is NaN (reported as n/a, claims "not tested").
#include "postproc/study/csv_columns.h"
#include "postproc/study/curve_metrics.h"

namespace fdem::study {

struct MetricOptions {
  double residual_fraction = 0.2;
  double plateau_fraction = 0.5;
  double stiffness_strain = 0.002;
  double rise_level = 0.9;
  double lateral_stress = 1e6;     // Pa, the confining stress the σxx servo holds
  double lateral_tolerance = 0.05;
};

struct CaseMetrics {
  double eps_a_reached = 0;
  double peak_qp = 0, eps_at_peak_qp = 0, residual_qp = 0;
  double stiffness_q = 0;  // Pa
  double max_contraction = 0, eps_at_max_contraction = 0;
  double dilation_rate = 0, final_eps_v = 0;
  double peak_ac = 0, residual_ac = 0;
  double peak_an = 0, residual_an = 0;
  double peak_at = 0, residual_at = 0;
  double mb_plateau = 0, mb_plateau_rel_std = 0, mb_rise_strain = 0;
  double final_rotation_mobility = 0;
  double coordination_initial = 0, coordination_residual = 0;
  double solid_fraction_initial = 0, solid_fraction_final = 0;
  double sff_rms = 0, sff_rel = 0;  // absolute, and relative to peak q/p
  double inertial_number_mean = 0, inertial_number_max = 0;
  double psi6_local_initial = 0, psi6_global_initial = 0;
  double lateral_off_target = 0;  // fraction of rows, in [0, 1]
};

// shear: the columns of shear.csv (eps_a required; the others optional).
// solid_fraction_initial: solid fraction at the start of shear (NaN if unknown); the
// final one follows from ε_v because the solid area is constant: φ = φ0 / (1 − ε_v).
CaseMetrics compute_case_metrics(const CsvColumns& shear, double solid_fraction_initial,
                                 const MetricOptions& opt = {});

// ½(a_c + a_n + a_t) per sample: the stress–force–fabric prediction of q/p [13].
Series sff_prediction(const CsvColumns& shear);

}  // namespace fdem::study
