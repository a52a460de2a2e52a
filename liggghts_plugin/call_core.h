#pragma once
// The border between core, which reports a failure by throwing a std::exception (core/ and
// the plugin's LIGGGHTS-free maths), and a LIGGGHTS style, which must end the run with
// Error::all or Error::one: those print the message on the right rank, write it to the log
// and stop every rank, where an exception escaping a style would abort without a word in
// the log. A style's call into core goes through call_core, which makes the exception's
// message, after "CONTEXT: " when a context is given, the error's, at the caller's FLERR.
//
// kAll when every rank makes the call on the same data and so fails alike (an input file
// every rank reads, a quantity every rank computes from gathered values); kOne when a rank
// may fail alone (a file rank 0 writes).
#include <exception>
#include <string>
#include <string_view>
#include <utility>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace fdem {

enum class FailingRanks { kAll, kOne };

// Error::all or Error::one with "CONTEXT: WHAT", or WHAT for an empty context.
[[noreturn]] void end_run(LAMMPS_NS::LAMMPS* lmp, const char* file, int line, FailingRanks ranks,
                          std::string_view context, const std::string& what);

// work(), or the end of the run if it throws.
template <class Work>
auto call_core(LAMMPS_NS::LAMMPS* lmp, const char* file, int line, FailingRanks ranks,
               std::string_view context, Work&& work) -> decltype(work()) {
  std::string what;
  try {
    return std::forward<Work>(work)();
  } catch (const std::exception& e) {
    what = e.what();
  }
  // Raised past the handler, from a copy of the message: nothing of the exception is in use
  // when Error::all or Error::one ends the process (they never return).
  end_run(lmp, file, line, ranks, context, what);
}

}  // namespace fdem
