#pragma once
// The sample's out-of-plane thickness t and grain density ρ have one source: the packing
// folder (packing.json). fdem/insert records them (fix fdem/packing, kept in restart
// files); a style that needs one takes the recorded value, and a value given explicitly
// in its command must agree with the record. This is the rule, LIGGGHTS-free so that it
// is unit-tested (tests/plugin/test_sample_values.cpp); fix_fdem_packing.h applies it.
#include <optional>
#include <string>

namespace fdem {

// Two values "agree" to this relative tolerance: packing.json and input scripts print
// the same number with different digits.
constexpr double kSampleValueTolerance = 1e-9;

// The value of `key` ("thickness", "density") for the command `style`: `given` (the
// keyword's value in the command, if any) or else `recorded` (the packing's, if any;
// `recorded_from` says where it came from, for messages). Throws std::runtime_error, with
// a message naming the style, the key and both values, when both exist and disagree, when
// neither exists, or when the value is not finite and > 0.
double resolve_sample_value(const std::string& style, const std::string& key,
                            std::optional<double> given, std::optional<double> recorded,
                            const std::string& recorded_from);

}  // namespace fdem
