// Every test that runs LIGGGHTS (label plugin or verification) has RUN_SERIAL and a
// timeout, as CTest itself reports them (ctest --show-only=json-v1). A list value among
// gtest_discover_tests' PROPERTIES once shifted the name/value pairs and dropped
// RUN_SERIAL, so that two verification runs wrote the same folder at the same time.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>

namespace {

nlohmann::json ctest_listing() {
  const std::string cmd =
      std::string("'") + FDEM_CTEST + "' --test-dir '" + FDEM_BUILD_DIR + "' -N --show-only=json-v1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + cmd);
  std::string text;
  char buf[65536];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) text.append(buf, n);
  if (pclose(pipe) != 0) throw std::runtime_error(cmd + " failed");
  return nlohmann::json::parse(text);
}

struct Props {
  std::set<std::string> labels, names;
  bool run_serial = false;
  double timeout = 0.0;
};

Props props_of(const nlohmann::json& test) {
  Props p;
  for (const auto& prop : test.value("properties", nlohmann::json::array())) {
    const std::string name = prop.at("name");
    p.names.insert(name);
    if (name == "LABELS")
      for (const auto& l : prop.at("value")) p.labels.insert(l.get<std::string>());
    if (name == "RUN_SERIAL") p.run_serial = prop.at("value").get<bool>();
    if (name == "TIMEOUT") p.timeout = prop.at("value").get<double>();
  }
  return p;
}

TEST(SuiteProperties, EveryLiggghtsRunIsSerialWithATimeout) {
  const nlohmann::json listing = ctest_listing();
  int runs = 0;
  for (const auto& test : listing.at("tests")) {
    const Props p = props_of(test);
    if (!p.labels.count("plugin") && !p.labels.count("verification")) continue;
    ++runs;
    const std::string name = test.at("name");
    EXPECT_TRUE(p.run_serial) << name << " runs LIGGGHTS but not RUN_SERIAL";
    EXPECT_GE(p.timeout, 60.0) << name << " has no timeout of its own";
  }
  EXPECT_GT(runs, 50) << "the plugin and verification tests are not labelled";
}

TEST(SuiteProperties, NoTestHasAPropertyCTestDoesNotKnow) {
  // A shifted name/value pair shows as a property named after a value ("long", "TRUE").
  const std::set<std::string> known = {"LABELS", "RUN_SERIAL", "TIMEOUT", "ENVIRONMENT",
                                       "WORKING_DIRECTORY", "SKIP_REGULAR_EXPRESSION",
                                       "FIXTURES_SETUP", "FIXTURES_REQUIRED", "FIXTURES_CLEANUP",
                                       "DEPENDS", "WILL_FAIL", "PASS_REGULAR_EXPRESSION",
                                       "FAIL_REGULAR_EXPRESSION", "DISABLED", "COST",
                                       "PROCESSORS", "RESOURCE_LOCK", "SKIP_RETURN_CODE"};
  // The listing is kept: `for (... : ctest_listing().at("tests"))` iterated a reference
  // into a temporary destroyed before the loop (heap-use-after-free under ASan).
  const nlohmann::json listing = ctest_listing();
  for (const auto& test : listing.at("tests"))
    for (const auto& name : props_of(test).names)
      EXPECT_TRUE(known.count(name)) << test.at("name").get<std::string>() << ": property " << name;
}

}  // namespace
