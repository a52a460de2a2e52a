#include "fourier_gen/sand_presets.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace fdem {

namespace {

namespace fs = std::filesystem;

// Names compare on their letters and digits only, lower case.
std::string name_key(const std::string& name) {
  std::string key;
  for (unsigned char c : name)
    if (std::isalnum(c)) key += static_cast<char>(std::tolower(c));
  return key;
}

SandPreset parse_sand(const nlohmann::json& j, const std::string& path, std::size_t index) {
  SandPreset s;
  const std::string where = fmt::format("{}: sand {}", path, index + 1);
  if (!j.is_object() || !j.contains("name") || !j["name"].is_string() || name_key(j["name"]).empty())
    throw std::runtime_error(where + ": no \"name\"");
  s.name = j["name"];
  const std::string what = fmt::format("{}: sand '{}'", path, s.name);
  const auto text = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_string() || j[key].get<std::string>().empty())
      throw std::runtime_error(fmt::format("{}: no \"{}\"", what, key));
    return j[key].get<std::string>();
  };
  s.citation = text("citation");
  s.source = text("source");
  if (!j.contains("D") || !j["D"].is_object() || j["D"].size() != s.D.size())
    throw std::runtime_error(fmt::format("{}: \"D\" must give the modes 2..8, no other", what));
  for (int n = 2; n <= 8; ++n) {
    const std::string key = std::to_string(n);
    if (!j["D"].contains(key) || !j["D"][key].is_number())
      throw std::runtime_error(fmt::format("{}: no number for D{}", what, n));
    const double v = j["D"][key];
    if (!(std::isfinite(v) && v > 0.0))
      throw std::runtime_error(fmt::format("{}: D{} = {} must be a measured amplitude, finite and > 0", what, n, v));
    s.D[n - 2] = v;
  }
  if (!j.contains("decay_high") || !j["decay_high"].is_number() || !std::isfinite(j["decay_high"].get<double>()))
    throw std::runtime_error(fmt::format("{}: \"decay_high\" must be a finite number", what));
  s.decay_high = j["decay_high"];
  return s;
}

}  // namespace

double fitted_decay_low(const SandPreset& sand) {
  double mx = 0.0, my = 0.0;
  for (int n = 3; n <= 7; ++n) mx += std::log(n / 3.0) / 5.0, my += std::log(sand.d(n)) / 5.0;
  double sxy = 0.0, sxx = 0.0;
  for (int n = 3; n <= 7; ++n) {
    const double x = std::log(n / 3.0) - mx;
    sxy += x * (std::log(sand.d(n)) - my);
    sxx += x * x;
  }
  return sxy / sxx;
}

std::string sand_presets_file() {
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = (exe.parent_path() / FDEM_DATA_FROM_BIN / "sands.json").lexically_normal();
    if (fs::is_regular_file(installed, ec)) return installed.string();
  }
  return FDEM_SANDS_SOURCE_FILE;
}

std::vector<SandPreset> read_sand_presets(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the sand presets", path));
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(fmt::format("{}: not JSON: {}", path, e.what()));
  }
  if (!doc.is_object() || doc["format"] != "fdem_sands" || doc["format_version"] != 1)
    throw std::runtime_error(fmt::format("{}: not an fdem_sands file of format_version 1", path));
  if (!doc.contains("sands") || !doc["sands"].is_array() || doc["sands"].empty())
    throw std::runtime_error(fmt::format("{}: no \"sands\"", path));
  std::vector<SandPreset> sands;
  for (std::size_t k = 0; k < doc["sands"].size(); ++k) {
    SandPreset s = parse_sand(doc["sands"][k], path, k);
    for (const SandPreset& other : sands)
      if (name_key(other.name) == name_key(s.name))
        throw std::runtime_error(fmt::format("{}: sands '{}' and '{}' have the same name", path, other.name, s.name));
    sands.push_back(std::move(s));
  }
  return sands;
}

const SandPreset& find_sand(const std::vector<SandPreset>& sands, const std::string& name) {
  std::string known;
  for (const SandPreset& s : sands) {
    if (name_key(s.name) == name_key(name)) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw std::invalid_argument(fmt::format("unknown sand '{}': the known sands are {} (fourier_gen sands)", name, known));
}

Spectrum sand_spectrum(const SandPreset& sand, int n_max, double decay_high) {
  if (n_max < 8) throw std::invalid_argument(fmt::format("sand {}: n_max = {} must be >= 8", sand.name, n_max));
  if (!std::isfinite(decay_high))
    throw std::invalid_argument(fmt::format("sand {}: decay_high (beta2) = {} must be finite", sand.name, decay_high));
  Spectrum s;
  s.D.assign(n_max + 1, 0.0);
  s.D[0] = 1.0;
  for (int n = 2; n <= 8; ++n) s.D[n] = sand.d(n);
  set_power_law_band(s, 8, n_max, sand.d(8), decay_high);
  return s;
}

}  // namespace fdem
