// fourier_gen sands: the sand presets of --sand (fourier_gen/data/sands.json, docs/sand_presets.md).
#include <iostream>
#include <memory>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fourier_gen/cli_commands.h"
#include "fourier_gen/sand_presets.h"

namespace fdem::cli {

namespace {

void print_table(const std::vector<SandPreset>& sands, const std::string& path) {
  fmt::print("{:<16} {:>6} {:>6} {:>6} {:>11} {:>6}  {}\n", "sand", "D2", "D3", "D8", "beta1 (fit)", "beta2", "citation");
  for (const SandPreset& s : sands)
    fmt::print("{:<16} {:>6.3f} {:>6.3f} {:>6.3f} {:>11.2f} {:>6.2f}  {}\n", s.name, s.d(2), s.d(3), s.d(8),
               fitted_decay_low(s), s.decay_high, s.citation);
  // Most presets share their source line: each distinct one once.
  std::set<std::string> seen;
  fmt::print("\n");
  for (const SandPreset& s : sands)
    if (seen.insert(s.source).second) fmt::print("source: {}\n", s.source);
  fmt::print("beta1 (fit): least-squares slope of ln D_n against ln(n/3), n = 3..7; --sand uses the measured "
             "D2..D8, not the fit.\nfile: {}\n", path);
}

nlohmann::json as_json(const std::vector<SandPreset>& sands) {
  nlohmann::json list = nlohmann::json::array();
  for (const SandPreset& s : sands) {
    nlohmann::json D;
    for (int n = 2; n <= 8; ++n) D[std::to_string(n)] = s.d(n);
    list.push_back({{"name", s.name}, {"D", D}, {"decay_low_fitted", fitted_decay_low(s)},
                    {"decay_high", s.decay_high}, {"citation", s.citation}, {"source", s.source}});
  }
  return list;
}

}  // namespace

void add_sands_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("sands", "list the published sand spectra that --sand takes (D2, D3, D8, decays, source)");
  cmd->add_flag("--json", *json, "print them as a JSON array instead of a table");
  cmd->callback([json] {
    const std::string path = sand_presets_file();
    const std::vector<SandPreset> sands = read_sand_presets(path);
    if (*json)
      std::cout << as_json(sands).dump(2) << "\n";
    else
      print_table(sands, path);
  });
}

}  // namespace fdem::cli
