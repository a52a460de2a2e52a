#pragma once
// The programs the batch runner starts (fourier_gen, the solver under mpirun, the progress
// monitor, the report), as child processes by posix_spawn. An interrupt (Ctrl-C, kill)
// of the runner stops them: once forward_stop_signals() is called, SIGINT, SIGTERM and
// SIGHUP (each unless the runner was started ignoring it) send SIGTERM to every child
// still running and set stop_requested().
#include <string>
#include <utility>
#include <vector>

#include <sys/types.h>

namespace fdem::study {

struct ChildCommand {
  ChildCommand(std::vector<std::string> words, std::string output_file = "", std::string working_dir = "")
      : argv(std::move(words)), output(std::move(output_file)), dir(std::move(working_dir)) {}
  std::vector<std::string> argv;  // argv[0] is found on PATH unless it holds a '/'
  std::string output;             // stdout and stderr into this file (truncated); "": the runner's
  std::string dir;                // the child's working folder; "": the runner's
};

// The CPU seconds a child and its descendants used (getrusage's user and system times).
struct ChildCpu {
  double user_s = 0, system_s = 0;
};

// Starts the child. Throws std::runtime_error naming the program if it cannot.
pid_t start_child(const ChildCommand& c);

// Waits for a child started by start_child: its exit status, or 128 + the signal that
// killed it (as a shell's $?).
int wait_child(pid_t pid);

// Waits for any child started by start_child: its pid (-1 if none is left), its status
// as wait_child's in `status`.
pid_t wait_any_child(int& status);

// start_child then wait_child (with the CPU seconds it used in `cpu`).
int run_child(const ChildCommand& c);
int run_child(const ChildCommand& c, ChildCpu& cpu);

// The child's stdout (its stderr left to the runner's) and its exit status in `status`.
std::string child_stdout(const std::vector<std::string>& argv, int& status);

void forward_stop_signals();
bool stop_requested();

// Whether process `pid` is still there.
bool process_alive(pid_t pid);

}  // namespace fdem::study
