// fdem_case: the batch runner (run-study, run-case: input_scripts/run_study.sh execs it)
// and its data handling, one subcommand per job, each a thin front end of a library
// function (study_runner.h, case_attempt.h, case_csv.h, case_record.h, case_timing.h,
// solver_log.h, study_spec.h), registered from the table below (case_commands.h,
// case_cli_<topic>.cpp). Outputs are written atomically.
//
//   fdem_case merge-csv --out FILE PART...      merge the CSVs of a run's attempts
//   fdem_case merge-attempts CASE_DIR           CASE/run/shear.csv := the whole curve
//   fdem_case write-case-json CASE_DIR --name N --d3 X ... --status S
//   fdem_case same-case CASE_DIR --d3 X --seed S ...   exit 0: the same run, finished
//   fdem_case stage-times ACTION CASE_DIR       new-attempt | pack --since T0 |
//                                               solver-start | solver-end --run OUT |
//                                               count-steps | summary
//   fdem_case monitor CASE_DIR --run OUT --name N --pid PID --poll S --target E
//   fdem_case progress RUN_DIR [--pid PID] [--target E] [--log LOG] [--every S] [--name N]
//                                               progress of any in.biaxial job (scripts/progress.sh)
//   fdem_case time-step LOG                     the time step the run printed
//   fdem_case resume-point CASE_DIR --name N    the checked restart file to resume from
//   fdem_case check-target CASE_DIR --target E  exit 0: eps_a reached 0.999 E
//   fdem_case same-packing COMMITTED REGENERATED   exit 0: a regenerated packing.json is
//                                               the committed one (else 1, what differs)
//   fdem_case expand-cases LIST.json            the case lines of a case list (study_spec.h)
//   fdem_case study-settings LIST.json          its shared settings, KEY=VALUE lines
//   fdem_case paper-cases [--d3 LIST --seed S --seeds N ...]   the paper's case lines
//   fdem_case solver-failed CASE_DIR --name N --attempt K --exit RC   the failure, on stderr
//   fdem_case publish CASE_DIR --to RESULTS/NAME   a finished case to the results
//   fdem_case copy-committed RESULTS/NAME --into DIR   and back into a case folder
//   fdem_case run-study SOURCE_DIR OPTIONS...   the batch runner (run_study.sh's options)
//   fdem_case run-case SOURCE_DIR --name N [--reference-job PID] OPTIONS...   one case of it
//   fdem_case sweep-knob KNOB values|default|reference   a knob of the speed×accuracy sweep
//   fdem_case sweep-case --source S --build B --out O --csv-dir C --n N --target E KNOB VALUE D3 SEED
//                                               one case of it (bench/speed_accuracy.sh)
//
// Exit status: 0 done (or "yes"), 1 "no" or an error (message on stderr), 2 same-case
// could not read the case; CLI11's codes for a bad command line.
#include "postproc/study/case_commands.h"

#include "fdem_version.h"

#include <fmt/format.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  CLI::App app{"fdem_case: the batch runner (input_scripts/run_study.sh) and its data handling"};
  app.set_version_flag("--version", fdem::version_line("fdem_case"), "print the version and exit");
  app.require_subcommand(1);
  int status = 0;
  using namespace fdem::study::cli;
  for (auto add : {add_curve_commands, add_record_commands, add_timing_commands, add_log_commands,
                   add_spec_commands, add_results_commands, add_study_commands, add_sweep_commands})
    add(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "fdem_case {}: {}\n", app.get_subcommands().front()->get_name(), e.what());
    return 1;
  }
  return status;
}
