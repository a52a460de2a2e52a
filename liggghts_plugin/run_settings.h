#pragma once
// The settings of the biaxial job (input_scripts/in.fdem_defaults) and the range each
// may take, in one table, so that a bad value is refused before the first step with its
// name, value and allowed range instead of failing hours later with a LIGGGHTS message
// that names neither (command fdem/check_settings). LIGGGHTS-free.
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fdem {

struct SettingRule {
  std::string name;
  bool integer = false;
  double lo = 0.0, hi = 0.0;  // allowed interval
  bool lo_open = false, hi_open = false;
  std::string meaning;  // what the setting is, for the message
  std::vector<std::string> choices;  // not empty: a word, one of these (no number range)
};

// Every setting of in.fdem_defaults that has a range or a list of choices.
const std::vector<SettingRule>& biaxial_setting_rules();

// Why `text` is not an allowed value of `rule`, or nothing when it is.
std::optional<std::string> setting_error(const SettingRule& rule, const std::string& text);

// Checks every rule whose setting `lookup` knows (nullopt: not defined), and the
// relations between settings (the consolidation block must be a multiple of the output
// and servo intervals). Returns one message per problem.
std::vector<std::string> check_biaxial_settings(
    const std::function<std::optional<std::string>(const std::string&)>& lookup);

// One `-var NAME VALUE...` of the command line, or one `variable NAME index VALUE...` of
// the input script.
struct VariableGiven {
  std::string name;
  std::vector<std::string> values;
};

// The command line's -var options against the index variables the input script defines
// (`defined`, the defaults a -var overrides; a -var of any other name is never read).
// One message per problem, in command-line order: a name the script does not define
// (with the closest one it does), a name given more than once (LIGGGHTS keeps the first
// and drops the others without a word; every value named), more than one value, and
// `thickness` / `density`, which are the packing's (packing.json), not settings.
std::vector<std::string> check_command_line_variables(const std::vector<VariableGiven>& given,
                                                      const std::vector<VariableGiven>& defined);

// The name of `candidates` closest to `name` (fewest one-character edits; the first of
// equally close ones), or "" when there is none.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace fdem
