// The rule by which the plugin's styles take the sample's thickness and density from the
// packing (liggghts_plugin/sample_values.h).
#include <gtest/gtest.h>

#include "liggghts_plugin/sample_values.h"

#include <stdexcept>
#include <string>

using fdem::resolve_sample_value;

namespace {
// The message of the exception f throws ("" if it throws none).
template <class F>
std::string message_of(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SampleValues, TheRecordIsTheDefault) {
  EXPECT_EQ(resolve_sample_value("compute fdem/stress", "thickness", std::nullopt, 0.5, "p"), 0.5);
}

TEST(SampleValues, AnAgreeingValueIsAccepted) {
  EXPECT_EQ(resolve_sample_value("compute fdem/stress", "density", 2650.0, 2650.0, "p"), 2650.0);
  // Agreement to printing precision: the record's value is the one used.
  EXPECT_EQ(resolve_sample_value("s", "thickness", 0.1 + 1e-12, 0.1, "p"), 0.1);
}

TEST(SampleValues, AContradictingValueIsRefusedNamingBothValues) {
  const std::string m = message_of([] {
    resolve_sample_value("compute fdem/stress", "density", 2500.0, 2650.0, "pk/packing.json");
  });
  EXPECT_NE(m.find("compute fdem/stress"), std::string::npos) << m;
  EXPECT_NE(m.find("density 2500"), std::string::npos) << m;
  EXPECT_NE(m.find("2650"), std::string::npos) << m;
  EXPECT_NE(m.find("pk/packing.json"), std::string::npos) << m;
  EXPECT_THROW(resolve_sample_value("s", "thickness", 1.0 + 1e-6, 1.0, "p"), std::runtime_error);
}

TEST(SampleValues, WithoutARecordTheGivenValueIsUsed) {
  EXPECT_EQ(resolve_sample_value("s", "thickness", 0.25, std::nullopt, ""), 0.25);
}

TEST(SampleValues, NeitherGivenNorRecordedIsAnError) {
  const std::string m =
      message_of([] { resolve_sample_value("fix fdem/dump", "thickness", std::nullopt, std::nullopt, ""); });
  EXPECT_NE(m.find("fix fdem/dump"), std::string::npos) << m;
  EXPECT_NE(m.find("thickness"), std::string::npos) << m;
}

TEST(SampleValues, NonPositiveValuesAreRefused) {
  EXPECT_THROW(resolve_sample_value("s", "thickness", 0.0, std::nullopt, ""), std::runtime_error);
  EXPECT_THROW(resolve_sample_value("s", "density", -1.0, 2650.0, "p"), std::runtime_error);
}
