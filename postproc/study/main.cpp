// fdem_study_report: reduces a study folder (input_scripts/run_study.sh) to
// docs/study.md, a per-case summary CSV (results/study_2000/study_summary.csv) and the
// figures of the paper.
#include "core/atomic_file.h"
#include "postproc/study/case_groups.h"
#include "postproc/study/gnuplot_figures.h"
#include "postproc/study/machine_info.h"
#include "postproc/study/ensemble_claims.h"
#include "postproc/study/rotation_snapshot.h"
#include "postproc/study/study_case.h"
#include "postproc/study/study_markdown.h"
#include "postproc/study/summary_table.h"

#include "fdem_version.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using namespace fdem::study;

namespace {

// The command line: the study folder, where the report goes, and the options of the
// metrics and of the claims.
struct ReportArgs {
  std::string study_dir, markdown = "docs/study.md", figures_dir = "docs/figures",
                         summary = "results/study_2000/study_summary.csv", scripts = FDEM_FIGURE_SCRIPTS_DIR;
  std::string rerun_dir;
  bool no_figures = false;
  bool timing_only = false;
  MetricOptions mo;
  ClaimOptions co;
};

void add_options(CLI::App& app, ReportArgs& a) {
  app.add_option("study_dir", a.study_dir, "study folder: one subfolder per case")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--markdown", a.markdown, "report to write")->capture_default_str();
  app.add_option("--figures", a.figures_dir, "folder for the PNG figures")->capture_default_str();
  app.add_option("--summary", a.summary, "per-case summary CSV to write")->capture_default_str();
  app.add_option("--scripts", a.scripts, "folder of the gnuplot scripts")->capture_default_str();
  app.add_flag("--no-figures", a.no_figures, "skip gnuplot (tables and claims only)");
  app.add_option("--rerun", a.rerun_dir,
                 "folder of a second, independent run of the same study: its claim verdicts "
                 "are set beside this run's")
      ->check(CLI::ExistingDirectory);
  app.add_flag("--timing", a.timing_only,
               "only print the wall-time table of the cases (bench/bench_study.sh) and write nothing");
  app.add_option("--stiffness-strain", a.mo.stiffness_strain,
                 "ε_a up to which the secant stiffness of q is taken")
      ->capture_default_str();
  app.add_option("--residual-fraction", a.mo.residual_fraction,
                 "last fraction of strain averaged for residual values")
      ->capture_default_str();
  app.add_option("--sff-tolerance", a.co.sff_tolerance,
                 "claim 7: largest RMS misfit relative to peak q/p")
      ->capture_default_str();
}

// The study's cases with duplicate seeds dropped; each drop is printed as a note and
// returned in `notes`. Throws if no case is left.
std::vector<StudyCase> load_cases(const std::string& study_dir, const MetricOptions& mo,
                                  std::vector<std::string>& notes) {
  auto dedup = drop_duplicate_seeds(load_study(study_dir, mo));
  for (const auto& n : dedup.notes) fmt::print("note: {}\n", n);
  if (dedup.kept.empty())
    throw std::runtime_error(fmt::format(
        "{}: no case folder with case.json and run/shear.csv", study_dir));
  notes = std::move(dedup.notes);
  return std::move(dedup.kept);
}

// Paths in the report are relative to the folder of the markdown file.
std::string relative_to(const fs::path& md_dir, const std::string& p) {
  return fs::relative(fs::absolute(p), md_dir).generic_string();
}

// Everything the report says but its images: cases, groups, claims, rate comparisons,
// notes, machine, options. Filled in place because in.groups point into in.cases: `in`
// must stay where it is (no copy) while the groups are used.
void fill_report_input(const ReportArgs& a, std::vector<StudyCase> cases, std::vector<std::string> notes,
                       const fs::path& md_dir, StudyReportInput& in) {
  in.study_dir = a.study_dir;
  in.cases = std::move(cases);
  in.groups = group_cases(in.cases);
  in.ensemble = is_ensemble(in.groups);
  in.claims = evaluate_paper_claims(in.cases, a.co);
  in.rates = compare_rates(in.cases);
  in.rate_ensembles = compare_rates_ensemble(in.cases);
  in.notes = std::move(notes);
  in.machine = describe_this_machine();
  in.summary_csv = relative_to(md_dir, a.summary);
  in.metric_options = a.mo;
  in.claim_options = a.co;
  if (!a.rerun_dir.empty()) {
    std::vector<std::string> rerun_notes;
    in.rerun_dir = a.rerun_dir;
    in.rerun_cases = load_cases(a.rerun_dir, a.mo, rerun_notes);
    in.rerun_claims = evaluate_paper_claims(in.rerun_cases, a.co);
  }
}

// The gnuplot figures, rendered, their png paths made relative to the report. Ensembles:
// mean ± standard error per D3 and the individual seeds; else one curve per case.
std::vector<FigureSpec> render_study_figures(const ReportArgs& a, const StudyReportInput& in,
                                             const fs::path& md_dir) {
  std::vector<FigureSpec> out;
  for (auto f : in.ensemble ? ensemble_figures(in.groups, a.figures_dir)
                            : study_figures(in.cases, a.figures_dir)) {
    render_figure(f, a.scripts);
    f.png = relative_to(md_dir, f.png);
    out.push_back(f);
  }
  return out;
}

// A ParaView series for every case that has grain dumps, and (with figures) the rotation
// snapshot of the most irregular main case among them.
void write_grain_views(const ReportArgs& a, const std::vector<StudyCase>& cases) {
  const StudyCase* snap = nullptr;
  for (const auto& c : cases) {
    if (write_paraview_series(c.dir) == 0) continue;
    fmt::print("ParaView series: {}/paraview/grains.pvd\n", c.dir);
    if (c.role == CaseRole::main && (!snap || c.d3 > snap->d3)) snap = &c;
  }
  if (snap && !a.no_figures)
    render_rotation_snapshot(snap->dir, fmt::format("D_3 = {}", snap->d3),
                             a.scripts, (fs::path(a.figures_dir) / "snapshot_rotation.png").string());
}

// Images made by other tools of the batch (fourier_gen figure) or by write_grain_views,
// as "caption|relative path", for those that exist.
std::vector<std::string> extra_figures(const ReportArgs& a, const fs::path& md_dir) {
  std::vector<std::string> out;
  for (const auto& [name, caption] :
       {std::pair{"fig2_grains.png", "Fig. 2: grains generated for each D3"},
        std::pair{"snapshot_rotation.png",
                  "Sheared sample coloured by accumulated rotation"}}) {
    const fs::path p = fs::path(a.figures_dir) / name;
    if (fs::exists(p)) out.push_back(fmt::format("{}|{}", caption, relative_to(md_dir, p.string())));
  }
  return out;
}

// The summary CSV and the markdown report, each written atomically, their folders
// created first.
void write_report(const ReportArgs& a, const StudyReportInput& in) {
  for (const auto& out : {a.summary, a.markdown})
    if (fs::path(out).has_parent_path()) fs::create_directories(fs::path(out).parent_path());
  fdem::write_file_atomically(a.summary, [&](std::ostream& o) { o << summary_csv(in.cases); });
  fdem::write_file_atomically(a.markdown, [&](std::ostream& o) { o << study_markdown(in); });
}

// One line per claim with its verdict, then one line saying what was written.
void print_outcome(const ReportArgs& a, const StudyReportInput& in) {
  for (const auto& c : in.claims)
    fmt::print("claim {}: {} — {}\n", c.number, verdict_name(c.verdict), c.statement);
  fmt::print("wrote {} ({} cases, {}), {}, {} figures\n", a.markdown, in.cases.size(),
             in.ensemble ? fmt::format("ensemble of seeds {}", seeds_description(in.groups))
                         : std::string("not an ensemble"),
             a.summary, in.figures.size());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Reduce a FourierDEM study folder to docs/study.md, a summary CSV and figures"};
  app.set_version_flag("--version", fdem::version_line("fdem_study_report"), "print the version and exit");
  ReportArgs args;
  add_options(app, args);
  CLI11_PARSE(app, argc, argv);

  try {
    std::vector<std::string> notes;
    std::vector<StudyCase> cases = load_cases(args.study_dir, args.mo, notes);
    if (args.timing_only) {
      double total = 0;
      for (const auto& c : cases)
        for (const auto& [stage, t] : c.stages) total += t.wall_s;
      std::cout << timing_table(cases)
                << fmt::format("\ntotal study wall time: {:.1f} s ({:.2f} h) over {} cases (sum of the cases; with "
                               "--jobs > 1 the elapsed time is shorter)\n",
                               total, total / 3600, cases.size());
      return 0;
    }
    const fs::path md_dir = fs::absolute(args.markdown).parent_path();
    StudyReportInput in;
    fill_report_input(args, std::move(cases), std::move(notes), md_dir, in);
    if (!args.no_figures) in.figures = render_study_figures(args, in, md_dir);
    write_grain_views(args, in.cases);
    in.extra_figures = extra_figures(args, md_dir);
    write_report(args, in);
    print_outcome(args, in);
  } catch (const std::exception& e) {
    std::cerr << "fdem_study_report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
