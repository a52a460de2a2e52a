#pragma once
// Whether a packing regenerated from its seed is the packing a committed case sheared.
// A finished case is committed as its curves and its packing.json only (the grains are
// reproducible: same seed => same packing); restoring it on another machine regenerates
// the packing and compares the two packing.json files.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace fdem::study {

// The first place where `regenerated` departs from `committed`, as
// "KEY.PATH: committed VALUE, regenerated VALUE" (or "... missing"); nullopt if none.
// Objects are compared key by key, recursively, anything else as a whole (numbers by
// value, so 1 and 1.0 are equal). Keys that only `regenerated` has are ignored: a newer
// generator may record more about the same packing (a statistic, a file it now writes).
std::optional<std::string> packing_difference(const nlohmann::json& committed,
                                              const nlohmann::json& regenerated);

// The same for two packing.json files; throws std::runtime_error naming the file that
// cannot be read or parsed.
std::optional<std::string> packing_file_difference(const std::string& committed_path,
                                                   const std::string& regenerated_path);

}  // namespace fdem::study
