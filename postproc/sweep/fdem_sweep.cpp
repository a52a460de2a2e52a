// fdem_sweep: one knob's sweep (docs/speed_accuracy/KNOB.csv, bench/speed_accuracy.sh)
// as the Markdown table of docs/speed_accuracy.md, with the knee, and as the data of its
// chart (bench/speed_accuracy_chart.sh).
//
//   fdem_sweep KNOB.csv --reference V --default V [--strain 0.15]
//              [--size-sweep n_grains.csv [--size-sweep other.csv ...]] [--study-grains 2000]
//              [--unpaired] [--no-knee]
//              [--chart-data DIR]
//
// The tolerance of the knee is half the seed scatter of a study-sized sample: from the
// n_grains sweep's cases of --study-grains grains if given and finished, else the seed
// scatter pooled over the knob's values, scaled by sqrt(n / study-grains).
#include "postproc/sweep/sweep_report.h"

#include "fdem_version.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace fdem::sweep;

int main(int argc, char** argv) {
  CLI::App app{"One knob's speed-accuracy sweep as a table, its knee and its chart data"};
  app.set_version_flag("--version", fdem::version_line("fdem_sweep"), "print the version and exit");
  std::string csv, chart_dir;
  std::vector<std::string> size_csvs;
  SweepLabels labels;
  double strain = 0.15;
  int study_grains = 2000;
  bool unpaired = false, no_knee = false;
  app.add_option("csv", csv, "KNOB.csv of bench/speed_accuracy.sh")->required()->check(CLI::ExistingFile);
  app.add_option("--reference", labels.reference_text, "the reference (finest) value")->required();
  app.add_option("--default", labels.default_text, "the current default value")->required();
  app.add_option("--strain", strain, "axial strain the cases were sheared to")->check(CLI::PositiveNumber);
  app.add_option("--size-sweep", size_csvs,
                 "n_grains.csv (and other sweeps at the study's size, pooled), for the scatter of a "
                 "study-sized sample");
  app.add_option("--study-grains", study_grains, "grains of a study sample")->check(CLI::PositiveNumber);
  app.add_flag("--unpaired", unpaired, "the values do not share packings (n_grains)");
  app.add_flag("--no-knee", no_knee, "do not look for a knee (a knob that is not a default)");
  app.add_option("--chart-data", chart_dir, "write the chart's data files into this folder");
  CLI11_PARSE(app, argc, argv);
  try {
    labels.paired = !unpaired;
    const auto cases = read_sweep_csv(csv);
    if (cases.empty()) throw std::runtime_error(fmt::format("{}: no finished case", csv));
    labels.knob = cases.front().knob;
    const auto points = summarize_sweep(cases, std::stod(labels.reference_text), strain, labels.paired);
    std::map<double, Tolerance> tolerance;
    std::vector<SweepCase> sized;
    std::string from;
    for (const auto& f : size_csvs) {
      if (!std::filesystem::exists(f)) continue;
      const auto part = read_sweep_csv(f);
      sized.insert(sized.end(), part.begin(), part.end());
      from += (from.empty() ? "" : ", ") + std::filesystem::path(f).filename().string();
    }
    if (!sized.empty()) tolerance = tolerance_from_size_sweep(sized, study_grains, from);
    for (const auto& p : points)
      if (!tolerance.count(p.d3))
        if (const auto t = tolerance_from_pooled_scatter(points, p.d3, cases.front().n_grains, study_grains))
          tolerance[p.d3] = *t;
    Knee knee;
    if (!no_knee) knee = find_knee(points, tolerance);
    std::cout << sweep_markdown(labels, points, tolerance, no_knee ? nullptr : &knee);
    if (!chart_dir.empty()) write_chart_data(points, chart_dir);
  } catch (const std::exception& e) {
    std::cerr << "fdem_sweep: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
