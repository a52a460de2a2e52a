#pragma once
// The figures of a case-list study beyond the ensemble curves (fdem_group_report): the
// effective stress paths of its undrained and cyclic cases, the loops of its cyclic
// cases, and the critical state lines of its series.
#include <string>
#include <vector>

#include "postproc/study/critical_state_line.h"
#include "postproc/study/gnuplot_figures.h"
#include "postproc/study/study_spec.h"

namespace fdem::study {

// stress_path.gp over every seed of the undrained and cyclic entries, and
// cyclic_loops.gp over the first seed of each cyclic entry; none if there are none.
std::vector<FigureSpec> loading_path_figures(const StudySpec& spec, const std::vector<CaseGroup>& groups,
                                             const std::string& figures_dir);

// critical_state_line.gp: one CSV of points per series (DATA/critical_state_<k>.csv,
// columns p, e, reached) and its fitted line; a series without any estimate (curves
// shorter than the window) is left out, and no figure is made without one.
std::vector<FigureSpec> critical_state_figures(const std::vector<CriticalStateSeries>& series,
                                               const std::string& figures_dir, const std::string& data_dir);

}  // namespace fdem::study
