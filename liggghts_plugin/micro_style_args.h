#pragma once
// The "rotation FIX_ID thickness T" keywords shared by compute fdem/micro and
// fix fdem/dump: both evaluate the same micromechanics, so they take the same inputs.
#include <string>

namespace LAMMPS_NS {
class Error;
class Force;
}  // namespace LAMMPS_NS

namespace fdem {

struct MicroStyleArgs {
  std::string rotation_id;  // ID of the fix fdem/rotation that tracks Δθ
  double thickness = 0.0;   // sample thickness t (m) of the stress per unit thickness
};

// Parses keyword/value pairs arg[first..narg); errors go through error->all naming
// `style` and the offending keyword. Both keywords are required.
MicroStyleArgs parse_micro_style_args(LAMMPS_NS::Error* error, LAMMPS_NS::Force* force,
                                      const char* style, int first, int narg, char** arg);

}  // namespace fdem
