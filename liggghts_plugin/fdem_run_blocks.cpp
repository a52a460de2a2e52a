#include "liggghts_plugin/fdem_run_blocks.h"

#include "liggghts_plugin/diverted_stream.h"

#include "comm.h"
#include "error.h"
#include "input.h"
#include "update.h"
#include "variable.h"

#include <fmt/format.h>
#include <mpi.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>

using namespace LAMMPS_NS;

namespace {

constexpr const char* kUsage = "expected 'fdem/run_blocks N max M until NAME [steady VAR RATE] log FILE'";

std::optional<long> positive_count(const char* text) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (*text == '\0' || *end != '\0' || errno == ERANGE || v < 1 || v > 2000000000L) return std::nullopt;
  return v;
}

// lmp->screen and lmp->logfile of rank 0 swapped for diverted streams while it lives.
class DivertedOutput {
 public:
  DivertedOutput(FILE*& screen, FILE*& logfile, FILE* side)
      : screen_(screen), logfile_(logfile), saved_screen_(screen), saved_logfile_(logfile) {
    // The side file keeps the log file's text, or the screen's if the run has no log file.
    if (logfile) logfile_stream_.emplace(logfile, side);
    if (screen) screen_stream_.emplace(screen, logfile ? nullptr : side);
    if (logfile) logfile = logfile_stream_->stream();
    if (screen) screen = screen_stream_->stream();
  }
  ~DivertedOutput() {
    screen_ = saved_screen_;
    logfile_ = saved_logfile_;
  }
  // The filter of the stream the side file keeps, if rank 0 has one.
  const fdem::BlockLogFilter* filter() const {
    if (logfile_stream_) return &logfile_stream_->filter();
    if (screen_stream_) return &screen_stream_->filter();
    return nullptr;
  }

 private:
  FILE*& screen_;
  FILE*& logfile_;
  FILE* saved_screen_;
  FILE* saved_logfile_;
  std::optional<fdem::DivertedStream> logfile_stream_, screen_stream_;
};

}  // namespace

void FdemRunBlocks::say(const std::string& line) {
  if (comm->me != 0) return;
  if (screen) std::fputs(line.c_str(), screen);
  if (logfile) std::fputs(line.c_str(), logfile);
}

// fdem/run_blocks N max M until NAME [steady VAR RATE] log FILE
void FdemRunBlocks::command(int narg, char** arg) {
  const bool has_steady = narg == 10 && std::strcmp(arg[5], "steady") == 0;
  if ((narg != 7 && !has_steady) || std::strcmp(arg[1], "max") != 0 || std::strcmp(arg[3], "until") != 0 ||
      std::strcmp(arg[narg - 2], "log") != 0)
    error->all(FLERR, fmt::format("Illegal fdem/run_blocks command: {}", kUsage).c_str());
  const auto steps = positive_count(arg[0]);
  if (!steps) error->all(FLERR, fmt::format("fdem/run_blocks: N = '{}' must be a whole number >= 1", arg[0]).c_str());
  const auto max_blocks = positive_count(arg[2]);
  if (!max_blocks)
    error->all(FLERR, fmt::format("fdem/run_blocks: max M = '{}' must be a whole number >= 1", arg[2]).c_str());
  const std::string name = arg[4];
  const int ivar = input->variable->find(arg[4]);
  if (ivar < 0 || !input->variable->equalstyle(ivar))
    error->all(FLERR, fmt::format("fdem/run_blocks: until '{}' is not an equal-style variable", name).c_str());
  // steady: NAME alone does not end the blocks while VAR still changes faster than RATE
  // per unit of simulated time over the last block (0: no such condition).
  int steady_var = -1;
  double max_rate = 0;
  if (has_steady) {
    steady_var = input->variable->find(arg[6]);
    if (steady_var < 0 || !input->variable->equalstyle(steady_var))
      error->all(FLERR, fmt::format("fdem/run_blocks: steady '{}' is not an equal-style variable", arg[6]).c_str());
    char* end = nullptr;
    max_rate = std::strtod(arg[7], &end);
    if (*arg[7] == '\0' || *end != '\0' || !(max_rate >= 0) || !std::isfinite(max_rate))
      error->all(FLERR, fmt::format("fdem/run_blocks: steady RATE = '{}' must be a number >= 0", arg[7]).c_str());
    if (max_rate == 0) steady_var = -1;
  }
  const std::string side_path = arg[narg - 1];

  FILE* side = nullptr;
  int opened = 1, open_error = 0;
  if (comm->me == 0) {
    side = std::fopen(side_path.c_str(), "w");
    opened = side != nullptr;
    open_error = errno;
  }
  MPI_Bcast(&opened, 1, MPI_INT, 0, world);
  if (!opened)
    error->all(FLERR, fmt::format("fdem/run_blocks: cannot write the log file '{}': {}", side_path,
                                  std::strerror(open_error)).c_str());

  const std::string steady_text =
      steady_var < 0 ? "" : fmt::format(" and v_{} changes by less than {:g} per unit time", arg[6], max_rate);
  say(fmt::format("fdem/run_blocks: blocks of {} steps until v_{} is non-zero{}, at most {}; LIGGGHTS's "
                  "output of the blocks in {}\n", *steps, name, steady_text, *max_blocks, side_path));
  const std::string run = fmt::format("run {} post no", *steps);
  bool header_shown = false;
  double previous = 0;
  for (long block = 1; block <= *max_blocks; ++block) {
    std::string header, row;
    {
      DivertedOutput diverted(screen, logfile, side);
      input->one(run.c_str());
      if (const fdem::BlockLogFilter* f = diverted.filter()) {
        header = f->thermo_header();
        row = f->last_thermo_row();
      }
    }
    if (!header_shown && !header.empty()) {
      say(fmt::format("{:>8} {}\n", "block", header));
      header_shown = true;
    }
    say(fmt::format("{:>8} {}\n", block, row));
    // Every rank evaluates them: the computes they read reduce over all ranks.
    bool steady = true;
    std::string rate_text;
    if (steady_var >= 0) {
      const double value = input->variable->compute_equal(steady_var);
      // The first block has nothing to compare with: it is never steady.
      const double rate = std::abs(value - previous) / (static_cast<double>(*steps) * update->dt);
      steady = block > 1 && rate < max_rate;
      rate_text = fmt::format(", v_{} changing by {:.3g} per unit time", arg[6], rate);
      previous = value;
    }
    if (input->variable->compute_equal(ivar) != 0.0 && steady) {
      say(fmt::format("fdem/run_blocks: v_{} is non-zero after {} blocks (step {}){}\n", name, block,
                      static_cast<long long>(update->ntimestep), rate_text));
      if (side) std::fclose(side);
      return;
    }
  }
  if (side) std::fclose(side);
  error->all(FLERR, fmt::format("fdem/run_blocks: did not converge: v_{} is still 0{} after {} blocks of {} "
                                "steps (LIGGGHTS's output of the blocks in {})",
                                name, steady_var < 0 ? "" : fmt::format(" or v_{} not steady", arg[6]),
                                *max_blocks, *steps, side_path).c_str());
}
