// fdem_metrics: the per-case metrics of the study (postproc/study/case_metrics.h) of one
// or more shear curves, one CSV row each, so that benchmarks and sweeps read the same
// numbers the study report prints:
//   fdem_metrics [--residual-fraction F] [--lateral-stress PA] [--columns a,b,...]
//                [--no-header] shear.csv ...
// --columns prints only the named columns, in that order (scripts address columns by
// name, never by position). A damaged curve is refused naming file and line (exit 1).
#include "postproc/study/case_metrics.h"

#include "fdem_version.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

using namespace fdem::study;

namespace {

// A finished shear curve of fix fdem/csv, read strictly. The study runner's reader
// (read_csv_columns) takes NaN and drops a cut last row, for a file a run is still
// writing; metrics of a result must not come from a damaged one. Refused, naming file
// and line (fdem::CsvError): a value that is not a finite number, a last row without its
// line end (cut short: its last number may be the start of another), a header without
// rows, a step that repeats or goes back (fix fdem/csv writes each step once, in order).
CsvColumns read_shear_curve(const std::string& path) {
  const std::string text = fdem::read_text_file(path);
  int last_line = 0;
  bool cut = false;
  for (fdem::CsvLineCursor c(text); c.next();) {
    last_line = c.line_no;
    cut = !c.complete;
  }
  if (cut) throw fdem::CsvError(path, last_line, "the last row has no line end: cut short (a copy of a run still writing?)");
  const fdem::CsvTable t = fdem::read_csv_table(path, {}, {"step", "eps_a"});
  if (t.rows.empty()) throw fdem::CsvError(path, last_line, "a header and no rows: no curve");
  const std::size_t step = t.column("step");
  for (std::size_t k = 1; k < t.rows.size(); ++k) {
    const double s = t.rows[k][step], before = t.rows[k - 1][step];
    if (s == before)
      throw fdem::CsvError(path, t.lines[k], fmt::format("step {} repeats line {} (a duplicated row)", s, t.lines[k - 1]));
    if (s < before)
      throw fdem::CsvError(path, t.lines[k], fmt::format("step {} comes after step {} (line {}): the rows are out of "
                                                         "order", s, before, t.lines[k - 1]));
  }
  CsvColumns c{path, t.header, std::vector<std::vector<double>>(t.header.size())};
  for (const auto& row : t.rows)
    for (std::size_t j = 0; j < row.size(); ++j) c.values[j].push_back(row[j]);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Per-case metrics of FourierDEM shear curves (shear.csv), as CSV"};
  app.set_version_flag("--version", fdem::version_line("fdem_metrics"), "print the version and exit");
  std::vector<std::string> files;
  MetricOptions opt;
  bool header = true;
  app.add_option("shear_csv", files, "shear.csv files")->required()->check(CLI::ExistingFile);
  app.add_option("--residual-fraction", opt.residual_fraction,
                 "post-peak window: the last fraction of the axial strain")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1.0));
  app.add_option("--lateral-stress", opt.lateral_stress, "the σxx the servo holds (Pa), for lateral_off_target")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  std::vector<std::string> wanted;
  app.add_option("--columns", wanted, "print only these columns, in this order")->delimiter(',');
  app.add_flag("!--no-header", header, "omit the header row");
  CLI11_PARSE(app, argc, argv);
  opt.plateau_fraction = opt.residual_fraction;
  using Metric = std::pair<const char*, double CaseMetrics::*>;
  const std::vector<Metric> all = {{"eps_a_reached", &CaseMetrics::eps_a_reached},
                                   {"peak_qp", &CaseMetrics::peak_qp},
                                   {"eps_at_peak_qp", &CaseMetrics::eps_at_peak_qp},
                                   {"post_peak_qp", &CaseMetrics::residual_qp},
                                   {"max_contraction", &CaseMetrics::max_contraction},
                                   {"eps_at_max_contraction", &CaseMetrics::eps_at_max_contraction},
                                   {"final_eps_v", &CaseMetrics::final_eps_v},
                                   {"mb_plateau", &CaseMetrics::mb_plateau},
                                   {"peak_ac", &CaseMetrics::peak_ac},
                                   {"inertial_number_mean", &CaseMetrics::inertial_number_mean},
                                   {"psi6_local_initial", &CaseMetrics::psi6_local_initial},
                                   {"psi6_global_initial", &CaseMetrics::psi6_global_initial},
                                   {"lateral_off_target", &CaseMetrics::lateral_off_target}};
  std::vector<Metric> shown;
  if (wanted.empty()) shown = all;
  for (const std::string& w : wanted) {
    const auto it = std::find_if(all.begin(), all.end(), [&](const Metric& m) { return w == m.first; });
    if (it == all.end()) {
      std::cerr << "fdem_metrics: --columns: no metric '" << w << "'\n";
      return 2;
    }
    shown.push_back(*it);
  }
  if (header) {
    std::cout << (wanted.empty() ? "file" : "");
    for (std::size_t k = 0; k < shown.size(); ++k)
      std::cout << (k > 0 || wanted.empty() ? "," : "") << shown[k].first;
    std::cout << '\n';
  }
  int status = 0;
  for (const std::string& f : files) {
    try {
      const CaseMetrics m =
          compute_case_metrics(read_shear_curve(f), std::numeric_limits<double>::quiet_NaN(), opt);
      std::string line = wanted.empty() ? f : "";
      for (std::size_t k = 0; k < shown.size(); ++k)
        line += fmt::format("{}{:.6g}", k > 0 || wanted.empty() ? "," : "", m.*(shown[k].second));
      std::cout << line << '\n';
    } catch (const std::exception& e) {
      std::cerr << "fdem_metrics: " << e.what() << '\n';
      status = 1;
    }
  }
  return status;
}
