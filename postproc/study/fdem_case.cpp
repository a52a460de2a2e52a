// fdem_case: the data handling of the batch runner (input_scripts/run_study.sh), one
// subcommand per job, each a thin front end of a library function (case_csv.h,
// case_record.h, case_timing.h, solver_log.h). Outputs are written atomically.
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
//   fdem_case newest-restart CASE_DIR           the restart file to resume from
//   fdem_case check-target CASE_DIR --target E  exit 0: eps_a reached 0.999 E
//   fdem_case same-packing COMMITTED REGENERATED   exit 0: a regenerated packing.json is
//                                               the committed one (else 1, what differs)
//   fdem_case expand-cases LIST.json            the case lines of a case list (study_spec.h)
//   fdem_case study-settings LIST.json          its shared settings, KEY=VALUE lines
//
// Exit status: 0 done (or "yes"), 1 "no" or an error (message on stderr), 2 same-case
// could not read the case; CLI11's codes for a bad command line.
#include "postproc/study/case_csv.h"
#include "postproc/study/case_record.h"
#include "postproc/study/case_timing.h"
#include "postproc/study/packing_identity.h"
#include "postproc/study/solver_log.h"
#include "postproc/study/study_spec.h"

#include "fdem_version.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <ctime>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include <signal.h>
#include <time.h>

using namespace fdem::study;
namespace fs = std::filesystem;

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int parse_count(const std::string& text, const std::string& what, int min) {
  static const std::regex re("(0|[1-9][0-9]{0,8})");
  if (!std::regex_match(text, re) || std::stoi(text) < min)
    throw std::invalid_argument(fmt::format("{}: '{}' is not an integer >= {}", what, text, min));
  return std::stoi(text);
}

// --- monitor ------------------------------------------------------------------------

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop_signal(int) { g_stop = 1; }

bool alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

// Sleeps `s` seconds unless a stop signal comes first.
void nap(double s) {
  timespec ts{static_cast<time_t>(s), static_cast<long>((s - static_cast<double>(static_cast<time_t>(s))) * 1e9)};
  while (!g_stop && nanosleep(&ts, &ts) != 0 && errno == EINTR) {
  }
}

// The loop of monitor and progress: a line every `poll` seconds while `pid` lives (while
// no stop signal comes, without a pid), and with `last_line` one more when it has ended
// (the job's last rows; the monitor has none, since the runner settles the timings then).
// `line(now)` prints what it has.
void poll_until_done(long pid, double poll, bool last_line, const std::function<void(double)>& line,
                     const char* what) {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: the signal ends the nap
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) sigaction(sig, &sa, nullptr);
  const auto once = [&] {
    try {
      line(now_s());
    } catch (const std::exception& e) {  // a file caught while being replaced: next poll
      fmt::print(stderr, "fdem_case {}: {}\n", what, e.what());
    }
    std::fflush(stdout);
  };
  while (!g_stop) {
    // Short naps, so that the end of the job is seen within a second.
    for (double slept = 0; slept < poll && !g_stop && (pid == 0 || alive(pid)); slept += 0.25) nap(0.25);
    if (g_stop || (pid != 0 && !alive(pid))) break;
    once();
  }
  if (last_line && pid != 0 && !g_stop) once();
}

MonitorState start_monitor(const std::string& name, double target) {
  MonitorState s;
  s.name = name;
  s.target = target;
  s.t_prev = s.t_prev_eps = now_s();
  return s;
}

int run_monitor(const std::string& case_dir, const std::string& run_dir, const std::string& name, long pid,
                double poll, double target) {
  MonitorState s = start_monitor(name, target);
  poll_until_done(pid, poll, false, [&](double now) { fmt::print("{}\n", monitor_poll(s, case_dir, run_dir, now)); },
                  "monitor");
  return 0;
}

int run_progress(const std::string& run_dir, const std::string& log, const std::string& name, long pid,
                 double every, double target) {
  MonitorState s = start_monitor(name, target);
  std::uintmax_t log_offset = 0;
  poll_until_done(pid, every, true, [&](double now) {
    if (!log.empty())
      for (const auto& m : new_fdem_messages(log, log_offset)) fmt::print("[{}] {}\n", name, m);
    const ProgressPoll p = poll_run(s, run_dir, now);
    if (p.prev_step || p.step > 0) fmt::print("{}\n", progress_line(p));
  }, "progress");
  return 0;
}

// --- stage-times ----------------------------------------------------------------------

int stage_times(const std::string& action, const std::string& case_dir, std::optional<double> since,
                const std::string& run_dir) {
  CaseTiming t = read_timing(case_dir);
  if (action == "new-attempt") {
    ++t.attempts;
    write_timing(case_dir, t);
    fmt::print("{}\n", t.attempts);
  } else if (action == "pack") {
    if (!since) throw std::invalid_argument("stage-times pack: --since T0 is required");
    add_pack_time(t, now_s() - *since);
    write_timing(case_dir, t);
  } else if (action == "solver-start") {
    start_solver(t, now_s());
    write_timing(case_dir, t);
  } else if (action == "solver-end") {
    if (run_dir.empty()) throw std::invalid_argument("stage-times solver-end: --run OUT_DIR is required");
    if (!t.solver_start)
      throw std::runtime_error(fmt::format("{}/timing.env: no solver-start before solver-end", case_dir));
    settle_attempt(t, now_s() - *t.solver_start, run_stage(run_dir));
    write_timing(case_dir, t);
  } else if (action == "count-steps") {
    count_steps(t, case_dir);
    write_timing(case_dir, t);
  } else {  // summary
    fmt::print("consolidate {}s / {} steps, shear {}s / {} steps\n", t.consolidate_s.text(), t.consolidate_steps,
               t.shear_s.text(), t.shear_steps);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fdem_case: the batch runner's data handling (input_scripts/run_study.sh)"};
  app.set_version_flag("--version", fdem::version_line("fdem_case"), "print the version and exit");
  app.require_subcommand(1);

  std::string out, case_dir, run_dir, log, name, action;
  std::vector<std::string> parts;

  auto* merge = app.add_subcommand("merge-csv", "merge the CSVs of a run's attempts (a resumed run repeats steps)");
  merge->add_option("--out", out, "merged CSV to write")->required();
  merge->add_option("parts", parts, "CSV files, in attempt order")->required()->check(CLI::ExistingFile);

  auto* attempts = app.add_subcommand("merge-attempts", "CASE/run/shear.csv := the curve of every attempt");
  attempts->add_option("case_dir", case_dir, "case folder")->required()->check(CLI::ExistingDirectory);

  // write-case-json: numbers are kept as given (validated as JSON numbers).
  std::string d3, seed, role = "main", reference, n_grains, ranks, strain_rate, rate_factor, target_strain,
                       inertial_target, status, dt_safety;
  auto* wcj = app.add_subcommand("write-case-json", "write CASE/case.json (timings from CASE/timing.env, the "
                                                   "integrator from the solver's attempt logs)");
  wcj->add_option("case_dir", case_dir, "case folder")->required()->check(CLI::ExistingDirectory);
  wcj->add_option("--name", name, "case name")->required();
  wcj->add_option("--d3", d3, "D3 of the packing")->required();
  wcj->add_option("--seed", seed, "packing seed")->required();
  wcj->add_option("--role", role, "main | scatter | rate")->capture_default_str();
  wcj->add_option("--reference", reference, "case a scatter or rate case repeats ('-' or empty: none)");
  wcj->add_option("--n-grains", n_grains, "grains of the packing")->required();
  wcj->add_option("--ranks", ranks, "MPI ranks")->required();
  wcj->add_option("--strain-rate", strain_rate, "strain rate (1/s)")->required();
  wcj->add_option("--rate-factor", rate_factor, "factor on the study's rate")->required();
  wcj->add_option("--target-strain", target_strain, "eps_a to reach")->required();
  wcj->add_option("--inertial-target", inertial_target, "inertial number the rate was chosen for")->required();
  wcj->add_option("--status", status, "running | done")->required();
  wcj->add_option("--dt-safety", dt_safety, "time step over the critical step the solver was given");
  std::string pack, vars;
  wcj->add_option("--pack", pack, "extra fourier_gen pack options of a case-list case (space separated)");
  wcj->add_option("--vars", vars, "in.biaxial settings of a case-list case (NAME=VALUE, space separated)");

  CaseIdentity want;
  auto* same = app.add_subcommand("same-case", "exit 0 if CASE_DIR is this run, finished (else 1)");
  same->add_option("case_dir", case_dir, "case folder")->required();
  same->add_option("--d3", want.d3)->required();
  same->add_option("--seed", want.seed)->required();
  same->add_option("--n-grains", want.n_grains)->required();
  same->add_option("--target-strain", want.target_strain)->required();
  same->add_option("--rate-factor", want.rate_factor)->required();
  same->add_option("--strain-rate", want.strain_rate)->required();
  same->add_option("--dt-safety", want.dt_safety, "time step factor (a case.json without one: 0.2)");
  same->add_option("--pack", want.pack, "extra pack options (space separated; none: '')");
  same->add_option("--vars", want.vars, "in.biaxial settings (space separated; none: '')");

  std::optional<double> since;
  double since_value = 0;
  auto* st = app.add_subcommand("stage-times", "CASE/timing.env: attempts, stage wall times and steps");
  st->add_option("action", action, "new-attempt | pack | solver-start | solver-end | count-steps | summary")
      ->required()
      ->check(CLI::IsMember({"new-attempt", "pack", "solver-start", "solver-end", "count-steps", "summary"}));
  st->add_option("case_dir", case_dir, "case folder")->required()->check(CLI::ExistingDirectory);
  auto* since_opt = st->add_option("--since", since_value, "pack: when it started (date +%s.%N)");
  st->add_option("--run", run_dir, "solver-end: the solver's OUT_DIR")->check(CLI::ExistingDirectory);

  long pid = 0;
  double poll = 10, target = 0;
  auto* mon = app.add_subcommand("monitor", "progress lines and stage times of a running solver");
  mon->add_option("case_dir", case_dir, "case folder")->required()->check(CLI::ExistingDirectory);
  mon->add_option("--run", run_dir, "the solver's OUT_DIR")->required();
  mon->add_option("--name", name, "case name")->required();
  mon->add_option("--pid", pid, "solver process; the monitor ends with it")->required()->check(CLI::PositiveNumber);
  mon->add_option("--poll", poll, "seconds between lines")->check(CLI::PositiveNumber)->capture_default_str();
  mon->add_option("--target", target, "eps_a to reach")->required();

  std::string progress_name = "run";
  double every = 5, progress_target = 0.05;
  auto* prog = app.add_subcommand("progress", "progress lines of a running in.biaxial job (and its fdem: messages)");
  prog->add_option("run_dir", run_dir, "the job's OUT_DIR")->required();
  prog->add_option("--pid", pid, "the job's process; progress ends with it (without: at Ctrl-C)")
      ->check(CLI::PositiveNumber);
  prog->add_option("--target", progress_target, "eps_a the shear goes to")->capture_default_str();
  prog->add_option("--log", log, "the job's LIGGGHTS log, for its fdem: messages");
  prog->add_option("--every", every, "seconds between lines")->check(CLI::PositiveNumber)->capture_default_str();
  prog->add_option("--name", progress_name, "prefix of the lines")->capture_default_str();

  auto* ts = app.add_subcommand("time-step", "the time step the run printed in its LIGGGHTS log");
  ts->add_option("log", log, "LIGGGHTS log file")->required();

  auto* nr = app.add_subcommand("newest-restart", "the restart file an interrupted case resumes from");
  nr->add_option("case_dir", case_dir, "case folder")->required()->check(CLI::ExistingDirectory);

  auto* ct = app.add_subcommand("check-target", "print the final eps_a; exit 0 if it reached 0.999 target");
  ct->add_option("case_dir", case_dir, "case folder")->required()->check(CLI::ExistingDirectory);
  ct->add_option("--target", target, "eps_a to reach")->required();

  std::string committed_packing, regenerated_packing;
  auto* sp = app.add_subcommand("same-packing", "exit 0 if a regenerated packing.json is the committed one "
                                                "(else 1 and what differs)");
  sp->add_option("committed", committed_packing, "packing.json of the committed case")->required();
  sp->add_option("regenerated", regenerated_packing, "packing.json of the regenerated packing")->required();

  std::string case_list;
  auto* expand = app.add_subcommand("expand-cases", "the case lines of a case list: NAME D3 SEED ROLE REF "
                                                    "FACTOR PACK VARS (input_scripts/studies/*.json)");
  expand->add_option("list", case_list, "case list (JSON)")->required();
  auto* settings = app.add_subcommand("study-settings", "the shared settings of a case list, KEY=VALUE lines");
  settings->add_option("list", case_list, "case list (JSON)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (*since_opt) since = since_value;

  try {
    if (*merge) {
      merge_csv_files(parts, out);
    } else if (*attempts) {
      merge_case_attempts(case_dir);
    } else if (*wcj) {
      CaseRecord r;
      r.name = name;
      r.d3 = JsonNumber::parse(d3, "--d3");
      r.seed = parse_count(seed, "--seed", 0);
      r.role = role;
      r.reference = reference == "-" ? "" : reference;
      r.n_grains = parse_count(n_grains, "--n-grains", 1);
      r.ranks = parse_count(ranks, "--ranks", 1);
      r.strain_rate = JsonNumber::parse(strain_rate, "--strain-rate");
      r.rate_factor = JsonNumber::parse(rate_factor, "--rate-factor");
      r.target_strain = JsonNumber::parse(target_strain, "--target-strain");
      r.inertial_target = JsonNumber::parse(inertial_target, "--inertial-target");
      r.status = status;
      r.timing = read_timing(case_dir);
      r.integrator = case_integrator(case_dir);
      if (!dt_safety.empty()) r.dt_safety = JsonNumber::parse(dt_safety, "--dt-safety");
      r.pack = pack;
      r.vars = vars;
      write_case_json(case_dir, r);
    } else if (*same) {
      try {
        return is_same_finished_case(case_dir, want) ? 0 : 1;
      } catch (const std::exception& e) {
        fmt::print(stderr, "fdem_case same-case: {}\n", e.what());
        return 2;
      }
    } else if (*st) {
      return stage_times(action, case_dir, since, run_dir);
    } else if (*mon) {
      return run_monitor(case_dir, run_dir, name, pid, poll, target);
    } else if (*prog) {
      return run_progress(run_dir, log, progress_name, pid, every, progress_target);
    } else if (*ts) {
      fmt::print("{}\n", time_step_from_log(log).text);
    } else if (*nr) {
      const std::string r = newest_restart(case_dir);
      if (!r.empty()) fmt::print("{}\n", r);
    } else if (*ct) {
      const auto eps = final_axial_strain(case_dir);
      fmt::print("{}\n", eps ? fmt::format("{}", *eps) : std::string("none"));
      return reached_target(eps, target) ? 0 : 1;
    } else if (*expand) {
      for (const CaseLine& c : expand_cases(read_study_spec(case_list))) fmt::print("{}\n", format_case_line(c));
    } else if (*settings) {
      fmt::print("{}", format_study_settings(read_study_spec(case_list)));
    } else if (*sp) {
      if (const auto d = packing_file_difference(committed_packing, regenerated_packing)) {
        fmt::print(stderr, "{} and {} differ at {}\n", committed_packing, regenerated_packing, *d);
        return 1;
      }
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "fdem_case {}: {}\n", app.get_subcommands().front()->get_name(), e.what());
    return 1;
  }
  return 0;
}
