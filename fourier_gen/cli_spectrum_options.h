#pragma once
// The spectrum options shared by the subcommands that generate grains (docs/method.md
// §2.2, docs/sand_presets.md): the law (--d3 [--d2 --d8/--tail --decay-low --decay-high]), a
// sand preset (--sand NAME, whose modes --d2/--d3/--d8/--decay-high override) or a
// spectrum file (--spectrum FILE), plus --nmax, --r0 and --points.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "core/fourier_spectrum.h"

namespace fdem {
struct SandPreset;
}

namespace fdem::cli {

struct SpectrumOptions {
  double d3 = 0.0, d2 = 0.0, d8 = 0.0, tail = 0.0;
  double decay_low = -2.0, decay_high = -2.0;
  int n_max = 64;
  std::string spectrum_file, sand;
  double r0 = 0.0065;
  int n_points = 0;  // only when --points is given: contour_points() chooses otherwise
  CLI::Option* d3_opt = nullptr;
  CLI::Option* d2_opt = nullptr;
  CLI::Option* d8_opt = nullptr;
  CLI::Option* tail_opt = nullptr;
  CLI::Option* decay_low_opt = nullptr;
  CLI::Option* decay_high_opt = nullptr;
  CLI::Option* file_opt = nullptr;
  CLI::Option* sand_opt = nullptr;
  CLI::Option* points_opt = nullptr;
  CLI::Option* r0_opt = nullptr;

  // Adds the options to `cmd`; `required` only documents that spectrum() will be called.
  void add_to(CLI::App* cmd, bool required);
  bool given() const { return d3_opt->count() > 0 || file_opt->count() > 0 || sand_opt->count() > 0; }
  // From the law, the sand or the file, refused (std::invalid_argument, naming the modes)
  // unless every phase draw gives a valid contour (require_valid_for_random_phases).
  // Throws CLI::RequiredError if none was given, CLI::ValidationError for options that
  // do not go together.
  Spectrum spectrum() const;
  // --points, refused if too few for `s` (require_contour_points), else the default for `s`.
  int contour_points(const Spectrum& s) const;
  // Where the spectrum came from and its D_n, as packing.json records it (docs/formats.md).
  nlohmann::json record(const Spectrum& s) const;

 private:
  double roughness() const;  // D8 from --d8 or --tail
  double sand_decay_high(const SandPreset& preset) const;  // --decay-high, else the preset's
};

}  // namespace fdem::cli
