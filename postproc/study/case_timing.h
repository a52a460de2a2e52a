#pragma once
// Where a case's wall time goes (fdem_case stage-times / monitor): a running solver's
// time is split between consolidation and shear at the monitor's poll resolution, then
// made to add up to the attempt's wall time; steps per stage from the run's CSVs; the
// progress line the monitor prints.
#include "postproc/study/case_record.h"

#include <optional>
#include <string>

namespace fdem::study {

enum class Stage { consolidate, shear };
const char* stage_name(Stage s);

// The stage a run (in.biaxial OUT_DIR) is in: shear once its shear.csv (or .part) has a
// data row, consolidation before.
Stage run_stage(const std::string& run_dir);

// `s` seconds more for `stage` ("%.3f", as the runner has always written them).
void add_stage_time(CaseTiming& t, Stage stage, double s);
void add_pack_time(CaseTiming& t, double s);

// "consolidate Xs / N steps, shear Ys / M steps": the runner's line of a finished case.
std::string timing_summary(const CaseTiming& t);

// Seconds since the epoch (the system clock): the clock of every time in timing.env.
double now_s();

// A new solver attempt starts at `now` (s since the epoch): remembers the two stage
// times of that moment.
void start_solver(CaseTiming& t, double now);

// When (s since the epoch) the consolidation of the attempt that start_solver() began
// ended: the time run_dir/consolidated.restart was last written, if this attempt wrote it
// (not before the attempt's start); nullopt otherwise (a resumed shear, or no file yet).
std::optional<double> consolidation_end(const CaseTiming& t, const std::string& run_dir);

// The attempt that start_solver() began has ended after `wall` s, in `stage_at_end`.
// Once the run reached the shear, its consolidation took Δc: from the attempt's start to
// `consolidated_at` (consolidation_end) when that is known, else what the polls gave it
// (a consolidation shorter than a poll then counts as shear); shear = shear at start +
// wall − Δc. An attempt that never reached the shear was all consolidation
// (consolidation at start + wall). Clears the solver_* fields. Throws std::logic_error if
// no attempt was started.
void settle_attempt(CaseTiming& t, double wall, Stage stage_at_end,
                    std::optional<double> consolidated_at = std::nullopt);

// Steps per stage of a finished case (CASE/run): consolidation = last step of
// consolidation.csv, shear = last − first step of shear.csv (0 for a missing or empty
// file).
void count_steps(CaseTiming& t, const std::string& case_dir);

// The last eps_a of CASE/run/shear.csv, if it has a row.
std::optional<double> final_axial_strain(const std::string& case_dir);

// Whether the case reached its target: final eps_a >= 0.999 · target.
bool reached_target(std::optional<double> eps, double target);

// One progress line of a running solver (the runner's monitor, fdem_case progress):
//   "[NAME] consolidate step       300      400 steps/s  p 9.1e+05 Pa  stress error 0.09"
//   "[NAME] shear       step      1200     1500 steps/s  eps_a 0.0200 / 0.050  q/p 0.213  ETA 0h01m"
// steps/s from the previous poll's step (0 on the first poll), the ETA from the strain
// reached since the last poll at which eps_a changed; p, stress error and q/p when the
// CSV has them.
struct ProgressPoll {
  std::string name;
  Stage stage = Stage::consolidate;
  long long step = 0;
  std::optional<long long> prev_step;
  double dt = 0;                       // s since the previous poll
  std::optional<double> eps, prev_eps;  // eps_a now and at the last change
  std::optional<double> p, stress_error, q_over_p;
  double t = 0, t_prev_eps = 0;         // when (s), now and at the last change
  double target = 0;
};
std::string progress_line(const ProgressPoll& p);

// One poll of the monitor of a running solver (run_dir its OUT_DIR) at `now` (s since the
// epoch): the time since the previous poll goes to the run's stage in CASE/timing.env,
// and the progress line is returned. The run's CSVs are read as they grow (a line being
// written is skipped).
struct MonitorState {
  std::string name;
  double target = 0;
  double t_prev = 0;  // previous poll (start: when the monitor started)
  std::optional<long long> prev_step;
  std::optional<double> prev_eps;
  double t_prev_eps = 0;
};
std::string monitor_poll(MonitorState& s, const std::string& case_dir, const std::string& run_dir, double now);

// The same poll without a case folder (fdem_case progress: any in.biaxial job).
ProgressPoll poll_run(MonitorState& s, const std::string& run_dir, double now);

}  // namespace fdem::study
