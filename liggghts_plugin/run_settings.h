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
};

// Every setting of in.fdem_defaults that has a range.
const std::vector<SettingRule>& biaxial_setting_rules();

// Why `text` is not an allowed value of `rule`, or nothing when it is.
std::optional<std::string> setting_error(const SettingRule& rule, const std::string& text);

// Checks every rule whose setting `lookup` knows (nullopt: not defined), and the
// relations between settings (the consolidation block must be a multiple of the output
// and servo intervals). Returns one message per problem.
std::vector<std::string> check_biaxial_settings(
    const std::function<std::optional<std::string>(const std::string&)>& lookup);

}  // namespace fdem
