#include "postproc/study/child_process.h"

#include <fmt/format.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace fdem::study {
namespace {

// The children running now, for the signal handler (a fixed table: the handler may not
// allocate). 0 = a free slot.
std::array<std::atomic<pid_t>, 1024> g_children{};
std::atomic<bool> g_stop{false};

extern "C" void on_stop(int) {
  g_stop = true;
  for (auto& c : g_children)
    if (const pid_t pid = c.load(); pid > 0) ::kill(pid, SIGTERM);
}

void remember(pid_t pid) {
  for (auto& c : g_children) {
    pid_t free_slot = 0;
    if (c.compare_exchange_strong(free_slot, pid)) return;
  }
}

void forget(pid_t pid) {
  for (auto& c : g_children) {
    pid_t mine = pid;
    if (c.compare_exchange_strong(mine, 0)) return;
  }
}

// start_child with `stdout_fd` (>= 0) as the child's stdout, and `close_fd` closed in it.
pid_t spawn(const ChildCommand& c, int stdout_fd, int close_fd) {
  std::vector<std::string> args = c.argv;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!c.output.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, c.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  if (stdout_fd >= 0) posix_spawn_file_actions_adddup2(&actions, stdout_fd, STDOUT_FILENO);
  if (close_fd >= 0) posix_spawn_file_actions_addclose(&actions, close_fd);
  if (!c.dir.empty()) posix_spawn_file_actions_addchdir_np(&actions, c.dir.c_str());
  // The child's dispositions are the runner's at its start (exec resets the handlers
  // forward_stop_signals sets): a signal the runner was started ignoring (nohup's HUP)
  // the child ignores too.
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", c.argv.front(), std::strerror(rc)));
  remember(pid);
  // A stop that came while it was starting: it is stopped too.
  if (g_stop) ::kill(pid, SIGTERM);
  return pid;
}

// waitpid(pid) through interruptions: the child's pid (-1 if there is none) and its
// status as a shell's $?.
pid_t reap(pid_t pid, int& status, ChildCpu* cpu = nullptr) {
  int raw = 0;
  pid_t got;
  rusage use{};
  while ((got = wait4(pid, &raw, 0, &use)) < 0 && errno == EINTR) {
  }
  if (got > 0 && cpu) {
    cpu->user_s = static_cast<double>(use.ru_utime.tv_sec) + 1e-6 * static_cast<double>(use.ru_utime.tv_usec);
    cpu->system_s = static_cast<double>(use.ru_stime.tv_sec) + 1e-6 * static_cast<double>(use.ru_stime.tv_usec);
  }
  if (got < 0) {
    status = 127;
    return got;
  }
  forget(got);
  status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return got;
}

}  // namespace

int wait_child(pid_t pid) {
  int status = 0;
  reap(pid, status);
  return status;
}

pid_t wait_any_child(int& status) { return reap(-1, status); }

pid_t start_child(const ChildCommand& c) { return spawn(c, -1, -1); }

int run_child(const ChildCommand& c) { return wait_child(start_child(c)); }

int run_child(const ChildCommand& c, ChildCpu& cpu) {
  int status = 0;
  reap(start_child(c), status, &cpu);
  return status;
}

std::string child_stdout(const std::vector<std::string>& argv, int& status) {
  int out[2];
  if (pipe(out) != 0) throw std::runtime_error(fmt::format("{}: no pipe", argv.front()));
  pid_t pid = 0;
  try {
    pid = spawn({argv, "", ""}, out[1], out[0]);
  } catch (...) {
    close(out[0]);
    close(out[1]);
    throw;
  }
  close(out[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(out[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  close(out[0]);
  status = wait_child(pid);
  return text;
}

void forward_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a sleep or wait sees the stop
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    // One the runner was started ignoring (nohup's HUP, a background job's INT) stays
    // ignored, as a shell's trap leaves it.
    struct sigaction was {};
    if (sigaction(sig, nullptr, &was) == 0 && was.sa_handler == SIG_IGN) continue;
    sigaction(sig, &sa, nullptr);
  }
}

bool stop_requested() { return g_stop; }

bool process_alive(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

}  // namespace fdem::study
