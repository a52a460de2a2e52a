#include "liggghts_plugin/micro_style_args.h"

#include "error.h"
#include "force.h"

#include <fmt/format.h>

#include <cstring>

namespace fdem {

MicroStyleArgs parse_micro_style_args(LAMMPS_NS::Error* error, LAMMPS_NS::Force* force,
                                      const char* style, int first, int narg, char** arg) {
  MicroStyleArgs a;
  for (int iarg = first; iarg < narg; ++iarg) {
    if (iarg + 1 >= narg)
      error->all(FLERR, fmt::format("Illegal {} command: '{}' needs a value", style,
                                    arg[iarg]).c_str());
    if (!std::strcmp(arg[iarg], "rotation")) {
      a.rotation_id = arg[++iarg];
    } else if (!std::strcmp(arg[iarg], "thickness")) {
      a.thickness = force->numeric(FLERR, arg[++iarg]);
    } else {
      error->all(FLERR, fmt::format("Illegal {} command: unknown keyword '{}'", style,
                                    arg[iarg]).c_str());
    }
  }
  if (a.rotation_id.empty())
    error->all(FLERR, fmt::format("Illegal {} command: 'rotation FIX_ID' is required",
                                  style).c_str());
  return a;
}

}  // namespace fdem
