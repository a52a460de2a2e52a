// fdem_case stage-times, monitor, progress: a case's stage wall times and steps
// (CASE/timing.env) and the progress lines of a running solver.
#include "postproc/study/case_commands.h"
#include "postproc/study/case_record.h"
#include "postproc/study/case_timing.h"
#include "postproc/study/solver_log.h"

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <signal.h>
#include <time.h>

namespace fdem::study::cli {
namespace {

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
    settle_attempt(t, now_s() - *t.solver_start, run_stage(run_dir), consolidation_end(t, run_dir));
    write_timing(case_dir, t);
  } else if (action == "count-steps") {
    count_steps(t, case_dir);
    write_timing(case_dir, t);
  } else {  // summary
    fmt::print("{}\n", timing_summary(t));
  }
  return 0;
}

}  // namespace

void add_timing_commands(CLI::App& app, int& status) {
  struct Opts {
    std::string action, case_dir, run_dir, name, log, progress_name = "run";
    double since = 0, poll = 10, target = 0, every = 5, progress_target = 0.05;
    long pid = 0;
  };
  auto o = std::make_shared<Opts>();

  auto* st = app.add_subcommand("stage-times", "CASE/timing.env: attempts, stage wall times and steps");
  st->add_option("action", o->action, "new-attempt | pack | solver-start | solver-end | count-steps | summary")
      ->required()
      ->check(CLI::IsMember({"new-attempt", "pack", "solver-start", "solver-end", "count-steps", "summary"}));
  st->add_option("case_dir", o->case_dir, "case folder")->required()->check(CLI::ExistingDirectory);
  auto* since = st->add_option("--since", o->since, "pack: when it started (date +%s.%N)");
  st->add_option("--run", o->run_dir, "solver-end: the solver's OUT_DIR")->check(CLI::ExistingDirectory);
  st->callback([o, since, &status] {
    status = stage_times(o->action, o->case_dir, *since ? std::optional<double>(o->since) : std::nullopt,
                         o->run_dir);
  });

  auto* mon = app.add_subcommand("monitor", "progress lines and stage times of a running solver");
  mon->add_option("case_dir", o->case_dir, "case folder")->required()->check(CLI::ExistingDirectory);
  mon->add_option("--run", o->run_dir, "the solver's OUT_DIR")->required();
  mon->add_option("--name", o->name, "case name")->required();
  mon->add_option("--pid", o->pid, "solver process; the monitor ends with it")->required()->check(CLI::PositiveNumber);
  mon->add_option("--poll", o->poll, "seconds between lines")->check(CLI::PositiveNumber)->capture_default_str();
  mon->add_option("--target", o->target, "eps_a to reach")->required();
  mon->callback([o, &status] { status = run_monitor(o->case_dir, o->run_dir, o->name, o->pid, o->poll, o->target); });

  auto* prog = app.add_subcommand("progress", "progress lines of a running in.biaxial job (and its fdem: messages)");
  prog->add_option("run_dir", o->run_dir, "the job's OUT_DIR")->required();
  prog->add_option("--pid", o->pid, "the job's process; progress ends with it (without: at Ctrl-C)")
      ->check(CLI::PositiveNumber);
  prog->add_option("--target", o->progress_target, "eps_a the shear goes to")->capture_default_str();
  prog->add_option("--log", o->log, "the job's LIGGGHTS log, for its fdem: messages");
  prog->add_option("--every", o->every, "seconds between lines")->check(CLI::PositiveNumber)->capture_default_str();
  prog->add_option("--name", o->progress_name, "prefix of the lines")->capture_default_str();
  prog->callback([o, &status] {
    status = run_progress(o->run_dir, o->log, o->progress_name, o->pid, o->every, o->progress_target);
  });
}

}  // namespace fdem::study::cli
