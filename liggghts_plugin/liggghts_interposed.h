#pragma once
// What liggghts_fdem learns by replacing a few functions of libliggghts with its own
// definitions (liggghts_interposed.cpp, linked into the executable only; see there for
// why each is replaced). With another driver than liggghts_fdem both lists stay empty.
#include <string>
#include <vector>

namespace fdem::internals {

// One index variable definition: NAME and its values.
struct VariableDefinition {
  std::string name;
  std::vector<std::string> values;
};

// Every -var / -v NAME VALUE... of the command line, in order, as LAMMPS's Input read
// them before the input script (it turns each into an index variable and then forgets
// the list; a second -var of the same name is dropped there, so it is kept here).
const std::vector<VariableDefinition>& command_line_variables();

// Every `variable NAME index VALUE...` command the input script has run so far, in order
// (also the ones LAMMPS skipped because a -var had defined NAME first: the script's
// defaults the command line overrides).
const std::vector<VariableDefinition>& script_index_variables();

}  // namespace fdem::internals
