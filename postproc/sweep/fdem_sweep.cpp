// fdem_sweep: one knob's sweep (results/speed_accuracy/KNOB.csv, bench/speed_accuracy.sh)
// as the Markdown table of docs/speed_accuracy.md, with the knee, and as the data of its
// chart (bench/speed_accuracy_chart.sh).
//
//   fdem_sweep KNOB.csv --reference V --default V [--strain 0.15]
//              (--margin-from SUMMARY.csv [SUMMARY.csv ...] [--margin-fraction 0.5] | --no-knee)
//              [--unpaired] [--cost wall|steps] [--chart-data DIR]
//
// A value is the knee when its paired errors are shown equivalent to the reference's
// within the margin at every D3: a fraction of the smallest difference of that D3 to
// another that the study resolves, the smallest over the summaries given
// (postproc/sweep/equivalence_margin.h;
// docs/speed_accuracy.md, "The decision rule").
#include "postproc/sweep/sweep_report.h"

#include "fdem_version.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace fdem::sweep;

int main(int argc, char** argv) {
  CLI::App app{"One knob's speed-accuracy sweep as a table, its knee and its chart data"};
  app.set_version_flag("--version", fdem::version_line("fdem_sweep"), "print the version and exit");
  std::string csv, chart_dir;
  std::vector<std::string> margin_from;
  SweepLabels labels;
  double strain = 0.15, margin_fraction = 0.5;
  bool unpaired = false, no_knee = false;
  app.add_option("csv", csv, "KNOB.csv of bench/speed_accuracy.sh")->required()->check(CLI::ExistingFile);
  app.add_option("--reference", labels.reference_text, "the reference (finest) value")->required();
  app.add_option("--default", labels.default_text, "the current default value")->required();
  app.add_option("--strain", strain, "axial strain the cases were sheared to")->check(CLI::PositiveNumber);
  auto* from = app.add_option("--margin-from", margin_from,
                               "the study summaries (results/study_2000*/study_summary.csv), ensembles of the study at "
                               "equivalent settings, whose resolved D3 differences set the margin per D3 (the smallest "
                               "over them)")
                   ->check(CLI::ExistingFile);
  app.add_option("--margin-fraction", margin_fraction, "the margin as this fraction of each D3's smallest resolved difference")
      ->check(CLI::Range(0.0, 1.0).description("in (0, 1]"));
  app.add_flag("--unpaired", unpaired, "the values do not share packings (n_grains)");
  std::string cost = "wall";
  app.add_option("--cost", cost,
                 "the cost: the shear's wall seconds (wall), or its steps (steps: for a knob that changes only "
                 "the steps, when the cases ran at different times or on different machines)")
      ->check(CLI::IsMember({"wall", "steps"}));
  auto* none = app.add_flag("--no-knee", no_knee, "do not look for a knee (a knob that is not a default)");
  from->excludes(none);
  app.add_option("--chart-data", chart_dir, "write the chart's data files into this folder");
  CLI11_PARSE(app, argc, argv);
  try {
    labels.paired = !unpaired;
    labels.cost = cost == "steps" ? CostMeasure::steps : CostMeasure::wall_seconds;
    const auto cases = read_sweep_csv(csv);
    if (cases.empty()) throw std::runtime_error(fmt::format("{}: no finished case", csv));
    labels.knob = cases.front().knob;
    const auto points = summarize_sweep(cases, std::stod(labels.reference_text), strain, labels.paired, labels.cost);
    if (!no_knee && margin_from.empty())
      throw std::runtime_error("a knee needs a margin: give --margin-from SUMMARY.csv, or --no-knee");
    if (!(margin_fraction > 0)) throw std::runtime_error("--margin-fraction must be above 0");
    const Margin margin = no_knee ? Margin{} : margin_from_studies(margin_from, margin_fraction);
    Knee knee;
    if (!no_knee) knee = find_knee(points, margin);
    std::cout << sweep_markdown(labels, points, margin, no_knee ? nullptr : &knee);
    if (!chart_dir.empty()) write_chart_data(points, chart_dir);
  } catch (const std::exception& e) {
    std::cerr << "fdem_sweep: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
