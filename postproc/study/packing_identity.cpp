#include "postproc/study/packing_identity.h"

#include "core/csv_table.h"

#include <fmt/format.h>

#include <stdexcept>

namespace fdem::study {
namespace {

std::optional<std::string> difference_at(const std::string& path, const nlohmann::json& committed,
                                         const nlohmann::json& regenerated) {
  if (committed.is_object() && regenerated.is_object()) {
    for (const auto& [key, value] : committed.items()) {
      const std::string here = path.empty() ? key : path + "." + key;
      if (!regenerated.contains(key)) return fmt::format("{}: committed {}, regenerated missing", here, value.dump());
      if (auto d = difference_at(here, value, regenerated.at(key))) return d;
    }
    return std::nullopt;
  }
  if (committed == regenerated) return std::nullopt;
  return fmt::format("{}: committed {}, regenerated {}", path.empty() ? "(whole file)" : path,
                     committed.dump(), regenerated.dump());
}

nlohmann::json parse_file(const std::string& path) {
  try {
    return nlohmann::json::parse(read_text_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: {}", path, e.what()));
  }
}

}  // namespace

std::optional<std::string> packing_difference(const nlohmann::json& committed,
                                              const nlohmann::json& regenerated) {
  return difference_at("", committed, regenerated);
}

std::optional<std::string> packing_file_difference(const std::string& committed_path,
                                                   const std::string& regenerated_path) {
  return packing_difference(parse_file(committed_path), parse_file(regenerated_path));
}

}  // namespace fdem::study
