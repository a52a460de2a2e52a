#include "liggghts_plugin/fdem_check_settings.h"

#include "liggghts_plugin/liggghts_interposed.h"
#include "liggghts_plugin/run_settings.h"

#include "error.h"
#include "input.h"
#include "variable.h"

#include <string>

using namespace LAMMPS_NS;

namespace {
std::vector<fdem::VariableGiven> as_given(const std::vector<fdem::internals::VariableDefinition>& list) {
  std::vector<fdem::VariableGiven> v;
  for (const auto& d : list) v.push_back({d.name, d.values});
  return v;
}
}  // namespace

// fdem/check_settings (no arguments): every -var of the command line must be a setting
// the input script defines, given once with one value; every setting of in.fdem_defaults
// that is defined as a variable is checked against its range. All problems are reported
// at once.
void FdemCheckSettings::command(int narg, char**) {
  if (narg != 0) error->all(FLERR, "Illegal fdem/check_settings command: takes no arguments");
  std::vector<std::string> errors =
      fdem::check_command_line_variables(as_given(fdem::internals::command_line_variables()),
                                         as_given(fdem::internals::script_index_variables()));
  const auto lookup = [&](const std::string& name) -> std::optional<std::string> {
    const char* v = input->variable->retrieve(const_cast<char*>(name.c_str()));
    if (!v) return std::nullopt;
    return std::string(v);
  };
  for (std::string& e : fdem::check_biaxial_settings(lookup)) errors.push_back(std::move(e));
  if (errors.empty()) return;
  std::string text = "fdem/check_settings:";
  for (const std::string& e : errors) text += "\n  " + e;
  error->all(FLERR, text.c_str());
}
