#pragma once
// Synthetic study data for the study tests: shear curves with the paper's trends built
// in (each trend switchable, so that every claim can be made to fail), and case folders
// laid out as input_scripts/run_study.sh leaves them.
#include "postproc/study/csv_columns.h"
#include "postproc/study/study_case.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace fdem::study::synthetic {

struct Law {
  double peak_slope = 1.0;      // d(peak q/p)/dD3
  double residual_slope = 0.6;  // d(residual q/p)/dD3
  double at_share_slope = 1.0;  // d(a_t share of 2q/p)/dD3; a_n loses the same share
  double mb_slope = 0.5;        // d(M_b plateau)/dD3
  double mb_disc = 0.0;         // M_b of discs (0 in the paper)
  double rotation_slope = -1.0; // d(rotation mobility rate)/dD3
  double contraction_slope = 0.5;  // d(initial contraction rate)/dD3
  double sff_misfit = 0.0;      // added to q/p only (breaks q/p = ½Σa)
  double seed_noise = 0.01;     // relative change per seed step (sample scatter)
  bool random_noise = false;    // true: relative change seed_noise · u, u in [−1, 1]
                                // pseudo-random per (D3, seed) (ensembles)
  bool with_micromechanics = true;  // false: only the stress/strain columns
};

// Deterministic pseudo-random number in [−1, 1] for a (D3, seed) pair.
inline double pseudo_uniform(double d3, int seed) {
  std::mt19937 g(static_cast<unsigned>(1000 * seed + std::lround(1000 * d3)) + 12345u);
  g.discard(3);
  return 2.0 * (g() / 4294967295.0) - 1.0;
}

inline CsvColumns shear_curves(const Law& law, double d3, int seed, double rate_factor = 1,
                               double target = 0.3, int rows = 301) {
  const double u = law.random_noise ? pseudo_uniform(d3, seed) : double(seed - 1);
  const double noise = 1 + law.seed_noise * u + 0.002 * (1 - rate_factor);
  const double P = (0.45 + law.peak_slope * d3) * noise;
  const double R = (0.30 + law.residual_slope * d3) * noise;
  const double eps_peak = 0.03, decay = 0.05;
  const double a = (0.1 + law.contraction_slope * d3) * noise, b = 2 + 20 * d3;
  const double eps_pt = a / (2 * b);  // contraction–dilation transition
  const double share_t = 0.1 + law.at_share_slope * d3, share_c = 0.4,
               share_n = 1 - share_t - share_c;
  const double M = law.mb_slope * d3 * noise + law.mb_disc * (d3 == 0);
  const double p = 1e6;

  CsvColumns t;
  t.path = "synthetic";
  t.names = {"step", "time", "eps_a", "eps_v", "sxx", "syy", "sxy", "p", "q", "q_over_p",
             "inertial_number"};
  if (law.with_micromechanics)
    for (const char* n : {"n_contacts", "coordination", "a_c", "theta_c", "a_n", "theta_n",
                          "a_t", "theta_t", "sff_q_over_p", "m_b", "rotation_mobility"})
      t.names.push_back(n);
  t.values.assign(t.names.size(), {});
  for (int i = 0; i < rows; ++i) {
    const double e = target * i / (rows - 1);
    const double qp_true = e <= eps_peak ? P * (e / eps_peak) * std::exp(1 - e / eps_peak)
                                         : R + (P - R) * std::exp(-(e - eps_peak) / decay);
    const double qp = qp_true + law.sff_misfit * (e > 0);
    const double q = qp * p;
    const double ev = a * e - b * e * e;
    std::vector<double> row{double(100 * i), 1e-3 * i / rate_factor, e, ev, p - q, p + q, 0,
                            p, q, qp, 1e-3 * rate_factor};
    if (law.with_micromechanics) {
      const double ac = share_c * 2 * qp_true, an = share_n * 2 * qp_true,
                   at = share_t * 2 * qp_true;
      const double mb = M * (1 - std::exp(-e * 2.3 / eps_pt));
      const double rot = (0.3 + law.rotation_slope * d3) * e;
      for (double v : {4000.0, 3.6 + d3, ac, 1.57, an, 1.57, at, 1.57, 0.5 * (ac + an + at),
                       mb, rot})
        row.push_back(v);
    }
    for (std::size_t j = 0; j < row.size(); ++j) t.values[j].push_back(row[j]);
  }
  return t;
}

inline StudyCase make_case(const Law& law, const std::string& name, double d3, int seed,
                           CaseRole role = CaseRole::main, const std::string& reference = "",
                           double rate_factor = 1) {
  StudyCase c;
  c.name = name;
  c.d3 = d3;
  c.seed = seed;
  c.role = role;
  c.reference = reference;
  c.rate_factor = rate_factor;
  c.shear = shear_curves(law, d3, seed, rate_factor);
  c.metrics = compute_case_metrics(c.shear, 0.85);
  c.done = true;
  return c;
}

// The default study: five D3 values, a second seed and a 4× slower repeat of D3 = 0.12.
inline std::vector<StudyCase> default_study(const Law& law, bool with_scatter = true) {
  std::vector<StudyCase> cases;
  for (double d3 : {0.0, 0.02, 0.06, 0.12, 0.18})
    cases.push_back(make_case(law, fmt::format("d3_{:.2f}", d3), d3, 1));
  if (with_scatter)
    cases.push_back(make_case(law, "d3_0.12_seed2", 0.12, 2, CaseRole::scatter, "d3_0.12"));
  cases.push_back(make_case(law, "d3_0.12_slow", 0.12, 1, CaseRole::rate, "d3_0.12", 0.25));
  return cases;
}

// An ensemble as run_study.sh --seeds N names it: d3_<D3>_s<k> for every D3 and seed,
// and (with_rate) d3_0.12_slow4_s<k>, 4× slower, for the same seeds.
inline std::vector<StudyCase> ensemble_study(Law law, int seeds, bool with_rate = true) {
  law.random_noise = true;
  std::vector<StudyCase> cases;
  for (int s = 1; s <= seeds; ++s)
    for (double d3 : {0.0, 0.02, 0.06, 0.12, 0.18})
      cases.push_back(make_case(law, fmt::format("d3_{:.2f}_s{}", d3, s), d3, s));
  if (with_rate)
    for (int s = 1; s <= seeds; ++s)
      cases.push_back(make_case(law, fmt::format("d3_0.12_slow4_s{}", s), 0.12, s,
                                CaseRole::rate, fmt::format("d3_0.12_s{}", s), 0.25));
  return cases;
}

inline void write_csv(const std::string& path, const CsvColumns& t) {
  std::ofstream o(path);
  for (std::size_t j = 0; j < t.names.size(); ++j) o << (j ? "," : "") << t.names[j];
  o << "\n";
  for (std::size_t i = 0; i < t.rows(); ++i) {
    for (std::size_t j = 0; j < t.names.size(); ++j)
      o << (j ? "," : "") << fmt::format("{:.12g}", t.values[j][i]);
    o << "\n";
  }
}

// Writes STUDY/NAME/{case.json, DONE, run/shear.csv, run/consolidation.csv,
// packing/grains.csv} for a case made by make_case.
inline void write_case_folder(const std::string& study, const StudyCase& c) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(study) / c.name;
  fs::create_directories(dir / "run");
  fs::create_directories(dir / "packing");
  write_csv((dir / "run" / "shear.csv").string(), c.shear);
  // 4 grains of 0.0425 m² in a 0.25 × 1 m box, consolidated by 20 %: solid fraction 0.85.
  std::ofstream((dir / "run" / "consolidation.csv").string())
      << "step,time,p,eps_v\n0,0,0,0\n1000,0.1,1e6,0.2\n";
  std::ofstream((dir / "packing" / "packing.json").string()) << R"({"Lx": 0.25, "Ly": 1.0})";
  std::ofstream((dir / "packing" / "grains.csv").string())
      << "id,x,y,theta,r0,area,mass,inertia\n"
      << "0,0,0,0,0.1,0.0425,1,1\n1,0,0,0,0.1,0.0425,1,1\n"
      << "2,0,0,0,0.1,0.0425,1,1\n3,0,0,0,0.1,0.0425,1,1\n";
  std::ofstream((dir / "case.json").string()) << fmt::format(
      R"({{"name":"{}","d3":{},"seed":{},"n_grains":4,"ranks":2,"role":"{}","reference":"{}",)"
      R"("strain_rate":{},"rate_factor":{},"target_strain":0.3,{})"
      R"("stages":{{"pack":{{"wall_s":1.5,"steps":0}},"consolidate":{{"wall_s":10,"steps":20000}},)"
      R"("shear":{{"wall_s":100,"steps":50000}}}}}})",
      c.name, c.d3, c.seed, role_name(c.role), c.reference, 1.5 * c.rate_factor,
      c.rate_factor, c.integrator.empty() ? "" : fmt::format(R"("integrator":"{}",)", c.integrator));
  std::ofstream((dir / "DONE").string()) << "done\n";
}

}  // namespace fdem::study::synthetic
