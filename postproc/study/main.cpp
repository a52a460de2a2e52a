// fdem_study_report: reduces a study folder (input_scripts/run_study.sh) to
// docs/study.md, a per-case summary CSV and the figures of the paper.
#include "core/atomic_file.h"
#include "postproc/study/case_groups.h"
#include "postproc/study/gnuplot_figures.h"
#include "postproc/study/machine_info.h"
#include "postproc/study/paper_claims.h"
#include "postproc/study/rotation_snapshot.h"
#include "postproc/study/study_case.h"
#include "postproc/study/study_markdown.h"
#include "postproc/study/summary_table.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;
using namespace fdem::study;

int main(int argc, char** argv) {
  CLI::App app{"Reduce a FourierDEM study folder to docs/study.md, a summary CSV and figures"};
  std::string study_dir, markdown = "docs/study.md", figures_dir = "docs/figures",
                         summary = "docs/study_summary.csv",
                         scripts = FDEM_FIGURE_SCRIPTS_DIR;
  bool no_figures = false;
  MetricOptions mo;
  ClaimOptions co;
  app.add_option("study_dir", study_dir, "study folder: one subfolder per case")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--markdown", markdown, "report to write")->capture_default_str();
  app.add_option("--figures", figures_dir, "folder for the PNG figures")->capture_default_str();
  app.add_option("--summary", summary, "per-case summary CSV to write")->capture_default_str();
  app.add_option("--scripts", scripts, "folder of the gnuplot scripts")->capture_default_str();
  app.add_flag("--no-figures", no_figures, "skip gnuplot (tables and claims only)");
  app.add_option("--stiffness-strain", mo.stiffness_strain,
                 "ε_a up to which the secant stiffness of q is taken")
      ->capture_default_str();
  app.add_option("--residual-fraction", mo.residual_fraction,
                 "last fraction of strain averaged for residual values")
      ->capture_default_str();
  app.add_option("--sff-tolerance", co.sff_tolerance,
                 "claim 7: largest RMS misfit relative to peak q/p")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    auto dedup = drop_duplicate_seeds(load_study(study_dir, mo));
    const auto cases = std::move(dedup.kept);
    for (const auto& n : dedup.notes) fmt::print("note: {}\n", n);
    if (cases.empty())
      throw std::runtime_error(fmt::format(
          "{}: no case folder with case.json and run/shear.csv", study_dir));
    const fs::path md_dir = fs::absolute(markdown).parent_path();
    const auto rel = [&](const std::string& p) {
      return fs::relative(fs::absolute(p), md_dir).generic_string();
    };

    StudyReportInput in;
    in.study_dir = study_dir;
    in.cases = cases;
    // Groups point into in.cases (which outlives them), not into `cases`.
    in.groups = group_cases(in.cases);
    in.ensemble = is_ensemble(in.groups);
    in.claims = evaluate_paper_claims(in.cases, co);
    in.rates = compare_rates(in.cases);
    in.rate_ensembles = compare_rates_ensemble(in.cases);
    in.notes = dedup.notes;
    in.machine = describe_this_machine();
    in.summary_csv = rel(summary);
    in.metric_options = mo;
    in.claim_options = co;
    if (!no_figures) {
      // Ensembles: mean ± standard error per D3 and the individual seeds; else one
      // curve per case.
      for (auto f : in.ensemble ? ensemble_figures(in.groups, figures_dir)
                                : study_figures(in.cases, figures_dir)) {
        render_figure(f, scripts);
        f.png = rel(f.png);
        in.figures.push_back(f);
      }
    }
    // Rotation snapshot of the most irregular main case that has grain dumps, and a
    // ParaView series for every case that has them.
    const StudyCase* snap = nullptr;
    for (const auto& c : cases) {
      if (write_paraview_series(c.dir) == 0) continue;
      fmt::print("ParaView series: {}/paraview/grains.pvd\n", c.dir);
      if (c.role == CaseRole::main && (!snap || c.d3 > snap->d3)) snap = &c;
    }
    if (snap && !no_figures)
      render_rotation_snapshot(snap->dir, fmt::format("D_3 = {}", snap->d3),
                               scripts, (fs::path(figures_dir) / "snapshot_rotation.png").string());
    // Images made by other tools of the batch (fourier_gen figure) or above.
    for (const auto& [name, caption] :
         {std::pair{"fig2_grains.png", "Fig. 2: grains generated for each D3"},
          std::pair{"snapshot_rotation.png",
                    "Sheared sample coloured by accumulated rotation"}}) {
      const fs::path p = fs::path(figures_dir) / name;
      if (fs::exists(p)) in.extra_figures.push_back(fmt::format("{}|{}", caption, rel(p.string())));
    }

    for (const auto& out : {summary, markdown})
      if (fs::path(out).has_parent_path()) fs::create_directories(fs::path(out).parent_path());
    fdem::write_file_atomically(summary, [&](std::ostream& o) { o << summary_csv(cases); });
    fdem::write_file_atomically(markdown, [&](std::ostream& o) { o << study_markdown(in); });
    for (const auto& c : in.claims)
      fmt::print("claim {}: {}{} — {}\n", c.number, verdict_name(c.verdict),
                 c.single_sample ? fmt::format(", {}", kSingleSampleMark) : "", c.statement);
    fmt::print("wrote {} ({} cases, {}), {}, {} figures\n", markdown, cases.size(),
               in.ensemble ? fmt::format("ensemble of seeds {}", seeds_description(in.groups))
                           : std::string("single sample per D3"),
               summary, in.figures.size());
  } catch (const std::exception& e) {
    std::cerr << "fdem_study_report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
