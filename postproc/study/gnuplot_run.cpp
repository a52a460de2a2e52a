#include "postproc/study/gnuplot_run.h"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace fdem::study {
namespace fs = std::filesystem;

void run_gnuplot(const std::string& script, const std::string& expression,
                 const std::string& png) {
  const fs::path final_png(png);
  if (final_png.has_parent_path()) fs::create_directories(final_png.parent_path());
  const std::string tmp =
      (final_png.parent_path() / fmt::format(".{}.tmp{}.png", final_png.stem().string(), getpid()))
          .string();
  std::vector<std::string> args{"gnuplot", "-e", fmt::format("{}; out='{}'", expression, tmp),
                                script};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start gnuplot (is gnuplot-nox installed?)");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(tmp)) {
    fs::remove(tmp);
    throw std::runtime_error(
        fmt::format("gnuplot {} failed (status {}) for {}", script, status, png));
  }
  fs::rename(tmp, final_png);
}

}  // namespace fdem::study
