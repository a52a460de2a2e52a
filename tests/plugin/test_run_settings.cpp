// The settings table of the biaxial job (fdem/check_settings): each bad value is refused
// with its name, value and allowed range; good defaults pass.
#include "liggghts_plugin/run_settings.h"

#include <gtest/gtest.h>

#include <map>

namespace {

using Settings = std::map<std::string, std::string>;

std::vector<std::string> check(const Settings& s) {
  return fdem::check_biaxial_settings([&](const std::string& name) -> std::optional<std::string> {
    const auto it = s.find(name);
    if (it == s.end()) return std::nullopt;
    return it->second;
  });
}

// The defaults of input_scripts/in.fdem_defaults.
Settings defaults() {
  return {{"target_strain", "0.05"}, {"strain_rate", "0.5"}, {"pressure", "1e6"},
          {"servo_gain", "2"}, {"servo_gain_shear", "0"}, {"servo_max_rate", "1.0"},
          {"servo_integral_time", "0.005"}, {"servo_max_rate_shear", "5.0"},
          {"stress_every", "100"}, {"servo_every", "2"}, {"kn", "4e8"}, {"kt_over_kn", "0.75"},
          {"gamma_n", "1e4"}, {"mu_consolidation", "0.0"}, {"mu_shear", "0.5"},
          {"damping_consolidation", "0.7"}, {"damping_shear", "0.0"}, {"tol_stress", "0.005"},
          {"tol_unbalanced", "0.01"}, {"consolidation_block", "2000"},
          {"consolidation_max_blocks", "500"}, {"dt", "0"}, {"dt_safety", "0.2"},
          {"skin", "1e-3"}, {"dtcrit_min_contacts", "6"}, {"output_every", "1000"}, {"thermo_every", "1000"},
          {"restart_every", "20000"}, {"dump_every", "0"}};
}

TEST(RunSettings, DefaultsPass) { EXPECT_TRUE(check(defaults()).empty()); }

TEST(RunSettings, EveryBadValueIsNamedWithItsRange) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"target_strain", "-0.05"}, {"target_strain", "abc"}, {"target_strain", "2"},
      {"strain_rate", "0"},       {"strain_rate", "-1"},    {"mu_shear", "-0.1"},
      {"dt_safety", "50"},        {"damping_shear", "1"},   {"output_every", "10.5"},
      {"kn", "nan"},              {"pressure", "1e6x"},     {"restart_every", "0"}};
  for (const auto& [name, value] : bad) {
    Settings s = defaults();
    s[name] = value;
    const auto errors = check(s);
    ASSERT_EQ(errors.size(), 1u) << name << " = " << value;
    EXPECT_NE(errors[0].find("setting " + name + " = '" + value + "'"), std::string::npos)
        << errors[0];
    EXPECT_NE(errors[0].find("allowed:"), std::string::npos) << errors[0];
  }
}

TEST(RunSettings, ConsolidationBlockMustBeAMultipleOfTheIntervals) {
  Settings s = defaults();
  s["consolidation_block"] = "2050";
  const auto errors = check(s);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("multiple of stress_every = 100"), std::string::npos) << errors[0];
}

TEST(RunSettings, UndefinedSettingsAreNotChecked) { EXPECT_TRUE(check({}).empty()); }

}  // namespace
