#pragma once
// Wall time spent in the project's styles, for bench/bench_plugin.sh: every per-step hook
// of an fdem style opens a ScopedStyleTime named after the style. Nested scopes (fix
// fdem/biaxial invoking compute fdem/stress) count towards the innermost style only, so
// the per-style times add up to the time spent in any of them. liggghts_fdem prints the
// totals at exit when the environment variable FDEM_STYLE_TIMES is set.
#include <mpi.h>

#include <cstdio>

namespace fdem {

class ScopedStyleTime {
 public:
  // `style` must outlive the program (the styles' kStyle string constants).
  explicit ScopedStyleTime(const char* style);
  ~ScopedStyleTime();
  ScopedStyleTime(const ScopedStyleTime&) = delete;
  ScopedStyleTime& operator=(const ScopedStyleTime&) = delete;
};

// Collective over `world`: one line per style with the largest and the mean per-rank
// time, then their total ("fdem style time total MAX MEAN"), written by rank 0 to `out`.
void report_style_times(MPI_Comm world, std::FILE* out);

}  // namespace fdem
