#include "liggghts_plugin/call_core.h"

#include "error.h"
#include "lammps.h"

#include <fmt/format.h>

#include <cstdlib>

namespace fdem {

void end_run(LAMMPS_NS::LAMMPS* lmp, const char* file, int line, FailingRanks ranks,
             std::string_view context, const std::string& what) {
  const std::string message = context.empty() ? what : fmt::format("{}: {}", context, what);
  if (ranks == FailingRanks::kAll) lmp->error->all(file, line, message.c_str());
  else lmp->error->one(file, line, message.c_str());
  std::abort();  // not reached: both end the process, but LIGGGHTS 3.8.0 declares neither noreturn
}

}  // namespace fdem
