// fdem_metrics: the per-case metrics of the study (postproc/study/case_metrics.h) of one
// or more shear curves, one CSV row each, so that benchmarks and sweeps read the same
// numbers the study report prints:
//   fdem_metrics [--residual-fraction F] [--label TEXT] shear.csv ...
#include "postproc/study/case_metrics.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <limits>

using namespace fdem::study;

int main(int argc, char** argv) {
  CLI::App app{"Per-case metrics of FourierDEM shear curves (shear.csv), as CSV"};
  std::vector<std::string> files;
  MetricOptions opt;
  bool header = true;
  app.add_option("shear_csv", files, "shear.csv files")->required()->check(CLI::ExistingFile);
  app.add_option("--residual-fraction", opt.residual_fraction,
                 "post-peak window: the last fraction of the axial strain")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1.0));
  app.add_flag("!--no-header", header, "omit the header row");
  CLI11_PARSE(app, argc, argv);
  opt.plateau_fraction = opt.residual_fraction;
  if (header)
    std::cout << "file,eps_a_reached,peak_qp,eps_at_peak_qp,post_peak_qp,max_contraction,"
                 "eps_at_max_contraction,final_eps_v,mb_plateau,peak_ac,inertial_number_mean\n";
  int status = 0;
  for (const std::string& f : files) {
    try {
      const CaseMetrics m =
          compute_case_metrics(read_csv_columns(f), std::numeric_limits<double>::quiet_NaN(), opt);
      std::cout << fmt::format("{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n",
                               f, m.eps_a_reached, m.peak_qp, m.eps_at_peak_qp, m.residual_qp,
                               m.max_contraction, m.eps_at_max_contraction, m.final_eps_v,
                               m.mb_plateau, m.peak_ac, m.inertial_number_mean);
    } catch (const std::exception& e) {
      std::cerr << "fdem_metrics: " << e.what() << '\n';
      status = 1;
    }
  }
  return status;
}
