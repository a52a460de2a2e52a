#include "liggghts_plugin/fdem_check_settings.h"

#include "liggghts_plugin/run_settings.h"

#include "error.h"
#include "input.h"
#include "variable.h"

#include <string>

using namespace LAMMPS_NS;

// fdem/check_settings (no arguments): every setting of in.fdem_defaults that is defined
// as a variable is checked; all problems are reported at once.
void FdemCheckSettings::command(int narg, char**) {
  if (narg != 0) error->all(FLERR, "Illegal fdem/check_settings command: takes no arguments");
  const auto lookup = [&](const std::string& name) -> std::optional<std::string> {
    const char* v = input->variable->retrieve(const_cast<char*>(name.c_str()));
    if (!v) return std::nullopt;
    return std::string(v);
  };
  const std::vector<std::string> errors = fdem::check_biaxial_settings(lookup);
  if (errors.empty()) return;
  std::string text = "fdem/check_settings:";
  for (const std::string& e : errors) text += "\n  " + e;
  error->all(FLERR, text.c_str());
}
