#include "postproc/study/summary_table.h"

#include "postproc/study/case_groups.h"
#include "postproc/study/ensemble_stats.h"

#include <fmt/format.h>

#include <cmath>

namespace fdem::study {
namespace {

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : "nan"; }

StageTiming stage(const StudyCase& c, const char* name) {
  const auto it = c.stages.find(name);
  return it == c.stages.end() ? StageTiming{} : it->second;
}

}  // namespace

const std::vector<MetricColumn>& metric_columns() {
  static const std::vector<MetricColumn> cols = {
      {"peak_qp", &CaseMetrics::peak_qp},
      {"eps_at_peak_qp", &CaseMetrics::eps_at_peak_qp},
      {"residual_qp", &CaseMetrics::residual_qp},
      {"stiffness_q_pa", &CaseMetrics::stiffness_q},
      {"max_contraction", &CaseMetrics::max_contraction},
      {"eps_at_max_contraction", &CaseMetrics::eps_at_max_contraction},
      {"dilation_rate", &CaseMetrics::dilation_rate},
      {"final_eps_v", &CaseMetrics::final_eps_v},
      {"peak_ac", &CaseMetrics::peak_ac},
      {"residual_ac", &CaseMetrics::residual_ac},
      {"peak_an", &CaseMetrics::peak_an},
      {"residual_an", &CaseMetrics::residual_an},
      {"peak_at", &CaseMetrics::peak_at},
      {"residual_at", &CaseMetrics::residual_at},
      {"mb_plateau", &CaseMetrics::mb_plateau},
      {"mb_plateau_rel_std", &CaseMetrics::mb_plateau_rel_std},
      {"mb_rise_strain", &CaseMetrics::mb_rise_strain},
      {"final_rotation_mobility", &CaseMetrics::final_rotation_mobility},
      {"coordination_initial", &CaseMetrics::coordination_initial},
      {"coordination_residual", &CaseMetrics::coordination_residual},
      {"solid_fraction_initial", &CaseMetrics::solid_fraction_initial},
      {"solid_fraction_final", &CaseMetrics::solid_fraction_final},
      {"psi6_local_initial", &CaseMetrics::psi6_local_initial},
      {"psi6_global_initial", &CaseMetrics::psi6_global_initial},
      {"sff_rms", &CaseMetrics::sff_rms},
      {"sff_rel", &CaseMetrics::sff_rel},
      {"inertial_number_mean", &CaseMetrics::inertial_number_mean},
      {"inertial_number_max", &CaseMetrics::inertial_number_max},
  };
  return cols;
}

std::string summary_csv(const std::vector<StudyCase>& cases) {
  std::string out = "name,role,d3,seed,n_grains,strain_rate,eps_a_reached";
  for (const auto& m : metric_columns()) out += fmt::format(",{}", m.name);
  out += ",wall_pack_s,wall_consolidate_s,wall_shear_s,steps_consolidate,steps_shear";
  out += ",group,group_n";
  for (const auto& m : metric_columns())
    out += fmt::format(",{0}_group_mean,{0}_group_sd,{0}_group_ci95", m.name);
  out += "\n";
  const auto groups = group_cases(cases);
  for (const auto& c : cases) {
    out += fmt::format("{},{},{},{},{},{},{}", c.name, role_name(c.role), num(c.d3), c.seed,
                       c.n_grains, num(c.strain_rate), num(c.metrics.eps_a_reached));
    for (const auto& m : metric_columns()) out += "," + num(c.metrics.*(m.field));
    const auto p = stage(c, "pack"), k = stage(c, "consolidate"), s = stage(c, "shear");
    out += fmt::format(",{},{},{},{},{}", num(p.wall_s), num(k.wall_s), num(s.wall_s),
                       k.steps, s.steps);
    const CaseGroup* g = find_group(groups, c);
    out += fmt::format(",{},{}", group_id(c), g ? g->cases.size() : 0);
    for (const auto& m : metric_columns()) {
      std::vector<double> v;
      if (g)
        for (const StudyCase* gc : g->cases) v.push_back(gc->metrics.*(m.field));
      const SampleStats st = sample_stats(v);
      out += fmt::format(",{},{},{}", num(st.mean), num(st.sd), num(st.half_width));
    }
    out += "\n";
  }
  return out;
}

}  // namespace fdem::study
