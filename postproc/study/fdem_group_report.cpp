// fdem_group_report: the report of a study run from a case list (input_scripts/run_study.sh
// --cases FILE): the cases, per-case means with 95 % intervals, the differences from the
// first case with Welch's intervals, the ensemble figures, and the per-case summary CSV.
#include "core/atomic_file.h"
#include "postproc/study/critical_state_line.h"
#include "postproc/study/group_figures.h"
#include "postproc/study/group_report.h"
#include "postproc/study/summary_table.h"

#include "fdem_version.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;
using namespace fdem::study;

int main(int argc, char** argv) {
  CLI::App app{"Report of a study run from a case list: means, 95 % intervals, differences, figures"};
  app.set_version_flag("--version", fdem::version_line("fdem_group_report"), "print the version and exit");
  std::string study_dir, list, markdown, figures_dir, summary, scripts = FDEM_FIGURE_SCRIPTS_DIR;
  bool no_figures = false;
  double kn = 4e8;
  CriticalStateCriteria cs;
  app.add_option("study_dir", study_dir, "study folder: one subfolder per case")->required()->check(CLI::ExistingDirectory);
  app.add_option("--cases", list, "the case list the study ran (input_scripts/studies/*.json)")->required();
  app.add_option("--markdown", markdown, "report to write")->required();
  app.add_option("--figures", figures_dir, "folder for the PNG figures")->required();
  app.add_option("--summary", summary, "per-case summary CSV to write")->required();
  app.add_option("--scripts", scripts, "folder of the gnuplot scripts")->capture_default_str();
  std::string figure_data;
  app.add_option("--figure-data", figure_data,
                 "folder for the data the figures draw (default: figure_data/ beside the summary CSV)");
  app.add_flag("--no-figures", no_figures, "skip gnuplot (tables only)");
  app.add_option("--kn", kn, "contact stiffness (N/m) of the cases that do not set kn, for kappa")
      ->capture_default_str();
  app.add_option("--cs-window", cs.window, "critical state: the last delta eps_a its rates are measured over")
      ->capture_default_str();
  app.add_option("--cs-max-dilatancy", cs.max_dilatancy, "critical state: largest |d eps_v / d eps_a|")
      ->capture_default_str();
  app.add_option("--cs-max-stress-ratio-rate", cs.max_stress_ratio_rate,
                 "critical state: largest |d(q/p) / d eps_a|")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const StudySpec spec = read_study_spec(list);
    const std::vector<StudyCase> cases = load_study(study_dir);
    const std::vector<CaseGroup> groups = group_by_entry(cases, spec);
    std::size_t finished = 0;
    for (const auto& g : groups) finished += g.cases.size();
    if (finished == 0) throw std::runtime_error(fmt::format("{}: no finished case of {}", study_dir, list));
    const fs::path md_dir = fs::absolute(markdown).parent_path();
    const auto series = critical_state_series(spec, groups, kn, cs);
    // The curves and points the figures draw are results: beside the summary, not in docs/.
    if (figure_data.empty()) figure_data = (fs::absolute(summary).parent_path() / "figure_data").string();
    std::vector<FigureSpec> figures;
    if (!no_figures) {
      std::vector<CaseGroup> drawn;
      for (const auto& g : groups)
        if (!g.cases.empty()) drawn.push_back(g);
      std::vector<FigureSpec> specs;
      for (FigureSpec f : ensemble_figures(drawn, figures_dir, "case", figure_data))
        // q/p, ε_v and the anisotropies; the paper's other figures test its own claims.
        if (f.script == "fig3_stress_volume.gp" || f.script == "fig4_anisotropy.gp") specs.push_back(f);
      for (const auto& list : {loading_path_figures(spec, groups, figures_dir), critical_state_figures(series, figures_dir, figure_data)})
        specs.insert(specs.end(), list.begin(), list.end());
      for (FigureSpec f : specs) {
        render_figure(f, scripts);
        f.png = fs::relative(fs::absolute(f.png), md_dir).generic_string();
        figures.push_back(f);
      }
    }
    for (const auto& out : {summary, markdown})
      if (fs::path(out).has_parent_path()) fs::create_directories(fs::path(out).parent_path());
    if (!figures.empty())
      fdem::write_file_atomically((fs::path(figure_data) / "README.md").string(), [&](std::ostream& o) {
        o << fmt::format("# The data of the figures of {}\n\n"
                         "Written by `fdem_group_report` with the report, from the study folder's cases "
                         "({}): mean_<case>.csv, the mean curves over the seeds with their standard "
                         "errors (COLUMN, COLUMN_se), and critical_state_<k>.csv, the critical states of "
                         "series k (p, e, reached). They are rewritten whenever the report is.\n",
                         fs::path(markdown).filename().string(), list);
      });
    fdem::write_file_atomically(summary, [&](std::ostream& o) { o << summary_csv(cases); });
    const std::string summary_rel = fs::relative(fs::absolute(summary), md_dir).generic_string();
    fdem::write_file_atomically(markdown, [&](std::ostream& o) {
      o << group_report_markdown(spec, groups, figures, summary_rel,
                                 critical_state_markdown(series, cs));
    });
    fmt::print("wrote {} ({} finished cases in {} groups), {}, {} figures\n", markdown, finished, groups.size(),
               summary, figures.size());
  } catch (const std::exception& e) {
    std::cerr << "fdem_group_report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
