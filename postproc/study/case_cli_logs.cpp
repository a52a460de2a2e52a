// fdem_case time-step, resume-point, solver-failed: what a case's solver
// logs and restart files say.
#include "postproc/study/case_commands.h"
#include "postproc/study/resume_point.h"
#include "postproc/study/solver_log.h"

#include <fmt/format.h>

#include <memory>
#include <string>

namespace fdem::study::cli {

void add_log_commands(CLI::App& app, int& /*status*/) {
  struct Opts {
    std::string log, case_dir, name;
    int attempt = 1, exit_code = 0;
  };
  auto o = std::make_shared<Opts>();

  auto* ts = app.add_subcommand("time-step", "the time step the run printed in its LIGGGHTS log");
  ts->add_option("log", o->log, "LIGGGHTS log file")->required();
  ts->callback([o] { fmt::print("{}\n", time_step_from_log(o->log).text); });

  // The runner's message for a failed attempt: where its outputs are, and the error.
  auto* sf = app.add_subcommand("solver-failed", "say on stderr that an attempt's solver failed, with its first error");
  sf->add_option("case_dir", o->case_dir, "case folder")->required();
  sf->add_option("--name", o->name, "case name")->required();
  sf->add_option("--attempt", o->attempt, "the attempt")->required()->check(CLI::PositiveNumber);
  sf->add_option("--exit", o->exit_code, "the solver's exit status")->required();
  sf->callback([o] { say_solver_failed(o->case_dir, o->name, o->attempt, o->exit_code); });

  // The restart to resume from, checked against its seal; what was removed or set aside
  // said on stderr, a rejection also in CASE/attempts.log.
  auto* rp = app.add_subcommand("resume-point", "the checked restart file an interrupted case resumes from "
                                                "(resume_point.h; nothing if none)");
  rp->add_option("case_dir", o->case_dir, "case folder")->required()->check(CLI::ExistingDirectory);
  rp->add_option("--name", o->name, "case name")->required();
  rp->callback([o] {
    if (const std::string restart = resume_point_said(o->case_dir, o->name); !restart.empty())
      fmt::print("{}\n", restart);
  });
}

}  // namespace fdem::study::cli
