#pragma once
// The "rotation FIX_ID [thickness T]" keywords shared by compute fdem/micro and
// fix fdem/dump: both evaluate the same micromechanics, so they take the same inputs.
// Without `thickness` the styles take the packing's (fdem::sample_thickness).
#include <optional>
#include <string>

namespace LAMMPS_NS {
class Error;
class Force;
}  // namespace LAMMPS_NS

namespace fdem {

struct MicroStyleArgs {
  std::string rotation_id;  // ID of the fix fdem/rotation that tracks Δθ
  std::optional<double> thickness;  // sample thickness t (m), if given in the command
};

// Parses keyword/value pairs arg[first..narg); errors go through error->all naming
// `style` and the offending keyword. `rotation` is required.
MicroStyleArgs parse_micro_style_args(LAMMPS_NS::Error* error, LAMMPS_NS::Force* force,
                                      const char* style, int first, int narg, char** arg);

}  // namespace fdem
