#pragma once
// What the batch runner needs from a finished, failed or interrupted solver run (fdem_case
// time-step / resume-point / solver-failed): the time step it printed, the restart file
// to resume from, and the error it stopped with.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fdem::study {

// The time step in.fdem_setup prints, from its line
//   fdem: critical time step DTCRIT s, time step DT s (dt_safety F)
// (the first such line; LIGGGHTS echoes the print command on a line starting with
// "print", which does not count). `text` is DT as printed.
struct TimeStepLine {
  std::string text;
  double value = 0;
  int line = 0;
};

// nullopt if `log_text` has no such line. Throws std::runtime_error naming
// `path`:line if DT is not a positive number.
std::optional<TimeStepLine> find_time_step(const std::string& log_text, const std::string& path);

// The time step of the log file at `path`. Throws std::runtime_error naming the file if it
// cannot be read or holds no time step line, or for what find_time_step() refuses.
TimeStepLine time_step_from_log(const std::string& path);

// The restart file an interrupted case resumes from (fix fdem/restart names): the
// shear.<step>.restart with the largest step in CASE/run/ or any CASE/resume<k>/ (equal
// steps: the latest attempt's), else CASE/run/consolidated.restart, else "" (the run
// never wrote one). FILE.tmp files (killed while writing) never count.
std::string newest_restart(const std::string& case_dir);

// The project's messages ("fdem: ..." lines: settings checked, time step, consolidated,
// errors of its styles) that the log at `path` gained since byte `offset`, which is
// advanced past the last complete line read. A log that does not exist yet has none.
std::vector<std::string> new_fdem_messages(const std::string& path, std::uintmax_t& offset);

// The integrator of the grains a solver log reports, from the line
//   fdem/integrator: CHOSEN (MODE requested)
// (the last such line); "" if the log text has none.
std::string integrator_in_log(const std::string& log_text);

// The integrator of a case's solver: that of the newest attempt log
// CASE/liggghts.log.attempt<k> that reports one; "" if none does or the case has no
// attempt log yet.
std::string case_integrator(const std::string& case_dir);

// The first error of a failed solver run, with the indented lines that continue it
// (fdem/check_settings: one line per setting), from the first of `files` that has a line
// starting "ERROR" (the log, else the screen, else mpirun's output: an error found on one
// rank, error->one, is in the log of rank 0 only). Empty if none has; a file that does
// not exist has none.
std::vector<std::string> first_solver_error(const std::vector<std::string>& files);

// The runner's message for a failed attempt K of case NAME, on stderr: where its outputs
// are (CASE/screen.attemptK, mpirun.log.attemptK, liggghts.log.attemptK) and the first
// error of them (first_solver_error), its lines prefixed "[NAME]   ".
void say_solver_failed(const std::string& case_dir, const std::string& name, int attempt, int exit_code);

}  // namespace fdem::study
