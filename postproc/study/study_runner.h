#pragma once
// The batch runner's study (input_scripts/run_study.sh, docs/study_howto.md): the
// committed cases restored, then (unless --restore-only / --report-only) every case run,
// --jobs at a time, each by a worker process (`fdem_case run-case`, case_attempt.h), and
// the report written.
#include "postproc/study/study_plan.h"

#include <string>
#include <vector>

namespace fdem::study {

// The order the cases start in: a rate case waits for its reference's consolidated
// state, so the rate cases go last (each part in the list's order).
std::vector<PlannedCase> run_order(const std::vector<PlannedCase>& cases);

// Runs the study of plan `p` (p.options already checked): the runner's exit status. The
// workers are `case_tool run-case SOURCE_DIR --name NAME [--reference-job PID] ARGS...`,
// with `args` the runner's own options.
int run_study(const StudyPlan& p, const std::string& case_tool, const std::vector<std::string>& args);

// The report: fdem_group_report for a case list other than the paper's (DOCS/<study>.md),
// else Figure 2 (once) and fdem_study_report (DOCS/study.md). Its exit status.
int make_report(const StudyPlan& p);

}  // namespace fdem::study
