#pragma once
// The subcommands of fdem_case (fdem_case.cpp's table), one registration function per
// case_cli_<topic>.cpp. Each adds its subcommands to `app` with a callback that runs the
// library function behind it and leaves the exit status in `status`: 0 done (or "yes"),
// 1 "no" (or an error: the callbacks throw, fdem_case prints the message), 2 a case that
// cannot be read.
#include <CLI/CLI.hpp>

namespace fdem::study::cli {

void add_curve_commands(CLI::App& app, int& status);   // merge-csv, merge-attempts, check-target
void add_record_commands(CLI::App& app, int& status);  // write-case-json, same-case, same-packing
void add_timing_commands(CLI::App& app, int& status);  // stage-times, monitor, progress
void add_log_commands(CLI::App& app, int& status);     // time-step, resume-point, solver-failed
void add_spec_commands(CLI::App& app, int& status);    // expand-cases, study-settings, paper-cases
void add_results_commands(CLI::App& app, int& status);  // publish, copy-committed
void add_study_commands(CLI::App& app, int& status);    // run-study, run-case
void add_sweep_commands(CLI::App& app, int& status);    // sweep-knob, sweep-case

}  // namespace fdem::study::cli
