#pragma once
// The study figures: which gnuplot script (postproc/figures/*.gp) draws which cases.
#include "postproc/study/case_groups.h"
#include "postproc/study/study_case.h"

#include <string>
#include <vector>

namespace fdem::study {

struct FigureSpec {
  std::string script;               // file name inside the scripts folder
  std::string png;                  // output path
  std::string caption;              // for the report
  std::vector<std::string> csvs;    // one shear.csv per curve
  std::vector<std::string> titles;  // legend entries (gnuplot enhanced text)
  std::string extra;  // more gnuplot -e assignments, e.g. "band=1; lts='1 1 2 2'"
};

// Legend title of a case, e.g. "D_3=0.12", "D_3=0.12(seed2)", "D_3=0.12(rate/4)".
std::string legend_title(const StudyCase& c);

// Figures 3, 4, 5, 7, 8 for the study (Fig. 3 also shows the scatter and rate cases
// as extra curves; Fig. 5 uses the main case with D3 closest to 0.06). Each figure
// draws only the cases that have its columns and is omitted if none has.
std::vector<FigureSpec> study_figures(const std::vector<StudyCase>& cases,
                                      const std::string& figures_dir);

// The figures of an ensemble (several seeds per D3; `groups` from group_cases): per
// figure the mean curve of every group with a ± one standard error band (mean_curves,
// written to FIGURES/ensemble/mean_<group id>.csv) and a second figure
// NAME_seeds.png with every seed as a thin line in its group's colour. Fig. 3 draws the
// slow-rate groups too, Figs. 4, 7, 8 the default-rate groups; Fig. 5 the mean curves of
// the default-rate group with D3 closest to 0.06.
// `grouped_by` names what a group stands for in the captions ("D3"; "case" for a case
// list's groups); `data_dir` is where the mean curves go ("": FIGURES/ensemble).
std::vector<FigureSpec> ensemble_figures(const std::vector<CaseGroup>& groups,
                                         const std::string& figures_dir,
                                         const std::string& grouped_by = "D3",
                                         const std::string& data_dir = "");

// The gnuplot -e variables of a figure (run_gnuplot adds `out`). Throws if a path or
// title contains a space or a quote (gnuplot word lists cannot hold them).
std::string gnuplot_expression(const FigureSpec& f, const std::string& scripts_dir);

// Draws f.png with run_gnuplot (gnuplot_run.h).
void render_figure(const FigureSpec& f, const std::string& scripts_dir);

}  // namespace fdem::study
