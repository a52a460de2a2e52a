// The settings table of the biaxial job (fdem/check_settings): each bad value is refused
// with its name, value and allowed range; good defaults pass.
#include "liggghts_plugin/run_settings.h"

#include "../core/test_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace {

using fdem::test::slurp;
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
          {"servo_gain", "20"}, {"servo_gain_shear", "0"}, {"servo_max_rate", "3.0"}, {"servo_loose_rate", "100"},
          {"servo_integral_time", "0.005"}, {"servo_max_rate_shear", "5.0"},
          {"stress_every", "100"}, {"servo_every", "2"}, {"kn", "4e8"}, {"kt_over_kn", "0.75"},
          {"gamma_n", "1e4"}, {"mu_consolidation", "0.0"}, {"mu_shear", "0.5"},
          {"damping_consolidation", "0.7"}, {"damping_shear", "0.0"}, {"tol_stress", "0.005"},
          {"tol_unbalanced", "0.01"}, {"tol_creep", "5e-3"}, {"consolidation_block", "1000"},
          {"consolidation_max_blocks", "500"}, {"dt", "0"}, {"dt_safety", "0.3"},
          {"skin", "1e-3"}, {"dtcrit_min_contacts", "6"}, {"output_every", "1000"}, {"thermo_every", "1000"},
          {"restart_every", "20000"}, {"dump_every", "0"}, {"vtk_every", "0"}};
}

TEST(RunSettings, DefaultsPass) { EXPECT_TRUE(check(defaults()).empty()); }

TEST(RunSettings, EveryBadValueIsNamedWithItsRange) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"target_strain", "-0.05"}, {"target_strain", "abc"}, {"target_strain", "2"},
      {"strain_rate", "0"},       {"strain_rate", "-1"},    {"mu_shear", "-0.1"},
      {"dt_safety", "50"},        {"damping_shear", "1"},   {"output_every", "10.5"},
      {"kn", "nan"},              {"pressure", "1e6x"},     {"restart_every", "0"},
      {"loading", "stress_path"}, {"cyclic_drainage", "partly"}, {"cyclic_amplitude", "0"},
      {"cyclic_amplitude", "-0.001"}, {"cyclic_cycles", "0"},    {"cyclic_cycles", "-3"}};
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

TEST(RunSettings, CountsAreIntegersInDigitsAndNumbersAreDecimal) {
  // LIGGGHTS's integer parser refuses "2e4" and "20000.0" (run, every, thermo): they
  // failed after the consolidation. Its number parser refuses hexadecimal and spaces.
  for (const auto& [name, value] : std::vector<std::pair<std::string, std::string>>{
           {"restart_every", "2e4"}, {"restart_every", "20000.0"}, {"output_every", "+1000"},
           {"consolidation_block", "3000000000"}, {"kn", "0x10"}, {"pressure", " 1e6"},
           {"pressure", "infinity"}}) {
    Settings s = defaults();
    s[name] = value;
    const auto errors = check(s);
    ASSERT_EQ(errors.size(), 1u) << name << " = " << value;
    EXPECT_NE(errors[0].find("setting " + name + " = '" + value + "'"), std::string::npos) << errors[0];
  }
}

TEST(RunSettings, ChoicesAreNamedWithTheAllowedWords) {
  Settings s = defaults();
  s["contact_loop"] = "foo";
  s["integrator"] = "rigid";
  const auto errors = check(s);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("setting integrator = 'rigid'"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("one of auto, discs, rigid2d, multisphere, spheres"), std::string::npos) << errors[0];
  EXPECT_NE(errors[1].find("setting contact_loop = 'foo'"), std::string::npos) << errors[1];
  EXPECT_NE(errors[1].find("one of lean, packaged"), std::string::npos) << errors[1];
  s["contact_loop"] = "packaged";
  s["integrator"] = "discs";
  EXPECT_TRUE(check(s).empty());
  s["integrator"] = "spheres";  // the old spelling of discs
  EXPECT_TRUE(check(s).empty());
}

namespace fs = std::filesystem;

const fs::path kScripts = fs::path(FDEM_SOURCE_DIR) / "input_scripts";

// `variable NAME index ...` lines of a script, in order.
std::vector<std::string> index_variables(const fs::path& script) {
  std::istringstream in(slurp(script));
  std::vector<std::string> names;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string cmd, name, style;
    if (words >> cmd >> name >> style && cmd == "variable" && style == "index") names.push_back(name);
  }
  return names;
}

const fdem::SettingRule& rule(const std::string& name) {
  for (const fdem::SettingRule& r : fdem::biaxial_setting_rules())
    if (r.name == name) return r;
  throw std::runtime_error("no rule " + name);
}

TEST(RunSettings, RulesAreTheSettingsOfTheDefaultsAndChoicesAreTheIncludeFiles) {
  const std::vector<std::string> defined = index_variables(kScripts / "in.fdem_defaults");
  for (const fdem::SettingRule& r : fdem::biaxial_setting_rules())
    EXPECT_NE(std::find(defined.begin(), defined.end(), r.name), defined.end())
        << r.name << " is checked but in.fdem_defaults does not define it";
  // And every setting is checked, but the two folders.
  for (const std::string& name : defined)
    if (name != "packing" && name != "out")
      EXPECT_NO_THROW(rule(name)) << name << " of in.fdem_defaults has no rule in run_settings.cpp";
  // A choice names an include file of input_scripts/ (integrator: auto, or the one
  // fdem/integrator chooses).
  const auto files = [](const std::string& prefix) {
    std::set<std::string> v;
    for (const auto& e : fs::directory_iterator(kScripts)) {
      const std::string f = e.path().filename().string();
      if (f.rfind(prefix, 0) == 0) v.insert(f.substr(prefix.size()));
    }
    return v;
  };
  int choices = 0;
  for (const fdem::SettingRule& r : fdem::biaxial_setting_rules()) {
    if (r.choices.empty()) continue;
    ++choices;
    // The cyclic loading's lateral axis is the one the drained and undrained loadings
    // include too: in.fdem_lateral_<X>.
    std::set<std::string> included =
        files(r.name == "cyclic_drainage" ? "in.fdem_lateral_" : "in.fdem_" + r.name + "_");
    // fdem/integrator chooses among the files; spheres is the old spelling of discs.
    if (r.name == "integrator") included.insert({"auto", "spheres"});
    EXPECT_EQ(std::set<std::string>(r.choices.begin(), r.choices.end()), included) << r.name;
  }
  EXPECT_GE(choices, 2);  // integrator, contact_loop, ...
  EXPECT_FALSE(rule("contact_loop").choices.empty());
}

// -var options against the index variables of a script.
using fdem::VariableGiven;
std::vector<std::string> check_vars(const std::vector<VariableGiven>& given) {
  std::vector<VariableGiven> defined;
  for (const std::string& n : index_variables(kScripts / "in.fdem_defaults")) defined.push_back({n, {"x"}});
  defined.push_back({"scripts", {"input_scripts"}});
  return fdem::check_command_line_variables(given, defined);
}

TEST(RunSettings, AnUnknownVarIsRefusedNamingItAndTheClosestSetting) {
  const auto errors = check_vars({{"packing", {"p"}}, {"target_strian", {"0.1"}}, {"out", {"o"}}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("-var target_strian '0.1': the input script has no setting target_strian "
                           "(the closest is target_strain)"),
            std::string::npos) << errors[0];
  // Variables the scripts define otherwise (equal style) are not settings either.
  EXPECT_EQ(check_vars({{"servo_gain_run", {"30"}}}).size(), 1u);
  EXPECT_EQ(fdem::closest_name("dt_safty", {"dt", "dt_safety", "skin"}), "dt_safety");
  EXPECT_EQ(fdem::closest_name("x", {}), "");
}

TEST(RunSettings, AVarGivenTwiceIsRefusedNamingEveryValue) {
  const auto errors = check_vars({{"dt_safety", {"0.2"}}, {"kn", {"1e8"}}, {"dt_safety", {"0.3"}}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("-var dt_safety given 2 times ('0.2', '0.3'): LIGGGHTS takes the first"),
            std::string::npos) << errors[0];
}

TEST(RunSettings, ThicknessAndDensityAreRefusedAsThePackingsValues) {
  const auto errors = check_vars({{"thickness", {"0.01"}}, {"density", {"2600"}}});
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("-var thickness '0.01': the sample's thickness is the packing's"), std::string::npos)
      << errors[0];
  EXPECT_NE(errors[1].find("-var density '2600': the sample's grain density is the packing's"),
            std::string::npos) << errors[1];
  for (const std::string& e : errors) EXPECT_NE(e.find("the packing's value is used"), std::string::npos) << e;
}

TEST(RunSettings, AVarWithSeveralValuesIsRefused) {
  const auto errors = check_vars({{"target_strain", {"0.05", "0.1"}}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("-var target_strain '0.05' '0.1': 2 values"), std::string::npos) << errors[0];
}

TEST(RunSettings, EveryVarOfTheScriptsDefaultsIsAccepted) {
  std::vector<VariableGiven> given;
  for (const std::string& n : index_variables(kScripts / "in.fdem_defaults")) given.push_back({n, {"1"}});
  given.push_back({"scripts", {"input_scripts"}});
  EXPECT_TRUE(check_vars(given).empty());
}

}  // namespace
