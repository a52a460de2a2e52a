#include "fourier_gen/cli_spectrum_options.h"

#include <fmt/format.h>

#include "fourier_gen/cli_output.h"
#include "fourier_gen/sand_presets.h"

namespace fdem::cli {

void SpectrumOptions::add_to(CLI::App* cmd, bool required) {
  d3_opt = cmd->add_option("--d3", d3,
                           "irregularity D3: D_n = D3 (n/3)^beta1 for 3 <= n <= 7; with --sand, scales the sand's "
                           "measured modes 3..7 so that D3 is this")
               ->check(non_negative());
  sand_opt = cmd->add_option("--sand", sand, "a published sand spectrum (fourier_gen sands lists them)");
  file_opt = cmd->add_option("--spectrum", spectrum_file, "spectrum file, 'n D_n' per line (instead of --d3 or --sand)")
                 ->check(CLI::ExistingFile);
  d2_opt = cmd->add_option("--d2", d2, "elongation D2 (with --d3, or replacing a --sand's)")->check(non_negative());
  d8_opt = cmd->add_option("--d8", d8,
                           "roughness D8: D_n = D8 (n/8)^beta2 for n >= 8 (with --d3, or replacing a --sand's D8 "
                           "and its tail)")
               ->check(non_negative());
  tail_opt = cmd->add_option("--tail", tail, "the same as --d8 (its older name)")->check(non_negative());
  decay_low_opt = cmd->add_option("--decay-low", decay_low, "beta1, the exponent of modes 3..7 (with --d3)")
                      ->check(finite_number())
                      ->capture_default_str();
  decay_high_opt = cmd->add_option("--decay-high", decay_high,
                                   "beta2, the exponent of modes 8..nmax (with --d3 or --sand; a sand's default is "
                                   "its preset's)")
                       ->check(finite_number())
                       ->capture_default_str();
  for (CLI::Option* other : {d3_opt, sand_opt, d2_opt, d8_opt, tail_opt, decay_low_opt, decay_high_opt}) {
    file_opt->excludes(other);
    other->excludes(file_opt);
  }
  cmd->add_option("--nmax", n_max, "highest harmonic")->check(CLI::Range(8, 64))->capture_default_str();
  r0_opt = cmd->add_option("--r0", r0, "mean radius r0 (m)")->check(length_m())->capture_default_str();
  points_opt = cmd->add_option("--points", n_points,
                               "contour points N (default max(128, 8 n) for the highest mode n with D_n > 0; "
                               "more than 2 n are needed)")
                   ->check(CLI::Range(16, 4096));
  if (required) d3_opt->description(d3_opt->get_description() + " (this, --sand or --spectrum is required)");
  // CLI11's needs() means all of them: these need one of --d3 and --sand.
  cmd->parse_complete_callback([this] {
    if (d3_opt->count() > 0 || sand_opt->count() > 0) return;
    for (const CLI::Option* o : {d2_opt, d8_opt, tail_opt, decay_low_opt, decay_high_opt})
      if (o->count() > 0) throw CLI::RequiresError(o->get_name(), "--d3 or --sand");
  });
}

double SpectrumOptions::sand_decay_high(const SandPreset& preset) const {
  return decay_high_opt->count() > 0 ? decay_high : preset.decay_high;
}

double SpectrumOptions::roughness() const {
  if (d8_opt->count() > 0 && tail_opt->count() > 0 && d8 != tail)
    throw CLI::ValidationError("--d8", fmt::format("--d8 {} and --tail {} disagree: they are the same D8, give one", d8, tail));
  return d8_opt->count() > 0 ? d8 : tail;
}

Spectrum SpectrumOptions::spectrum() const {
  if (!given()) throw CLI::RequiredError("--d3, --sand or --spectrum");
  Spectrum s;
  if (file_opt->count() > 0) {
    s = read_spectrum_file(spectrum_file, n_max);
  } else if (sand_opt->count() > 0) {
    if (decay_low_opt->count() > 0)
      throw CLI::ValidationError("--decay-low", "a sand's modes 3..7 are measured, not a law: --d3 scales them");
    const std::vector<SandPreset> sands = read_sand_presets(sand_presets_file());
    const SandPreset& preset = find_sand(sands, sand);
    const bool rough = d8_opt->count() > 0 || tail_opt->count() > 0;
    s = sand_spectrum(preset, n_max, sand_decay_high(preset));
    // An override sets its band's amplitude and keeps the band's measured (or assumed)
    // shape, so that "--sand toyoura --d3 0.05" is Toyoura with half its irregularity.
    if (d2_opt->count() > 0) s.D[2] = d2;
    if (d3_opt->count() > 0)
      for (int n = 3; n <= 7; ++n) s.D[n] = preset.d(n) * (d3 / preset.d(3));
    if (rough) set_power_law_band(s, 8, n_max, roughness(), sand_decay_high(preset));
  } else {
    SpectrumLaw law;
    law.d3 = d3;
    law.d2 = d2;
    law.d8 = roughness();
    law.decay_low = decay_low;
    law.decay_high = decay_high;
    law.n_max = n_max;
    s = spectrum_from_law(law);
  }
  require_valid_for_random_phases(s);
  return s;
}

int SpectrumOptions::contour_points(const Spectrum& s) const {
  if (points_opt->count() == 0) return default_contour_points(s);
  require_contour_points(s, n_points, "--points");
  return n_points;
}

nlohmann::json SpectrumOptions::record(const Spectrum& s) const {
  nlohmann::json j;
  if (file_opt->count() > 0) {
    j = {{"source", "file"}, {"file", spectrum_file}};
  } else if (sand_opt->count() > 0) {
    const std::vector<SandPreset> sands = read_sand_presets(sand_presets_file());
    const SandPreset& preset = find_sand(sands, sand);
    j = {{"source", "sand"}, {"sand", preset.name}, {"citation", preset.citation}, {"n_max", n_max},
         {"decay_high", sand_decay_high(preset)}};
    nlohmann::json overrides = nlohmann::json::object();
    if (d2_opt->count() > 0) overrides["d2"] = d2;
    if (d3_opt->count() > 0) overrides["d3"] = d3;
    if (d8_opt->count() > 0 || tail_opt->count() > 0) overrides["d8"] = roughness();
    j["overrides"] = overrides;
  } else {
    // "tail" is D8's name in packings written before --d8: the study compares them entry by entry.
    j = {{"source", "law"}, {"d3", d3}, {"d2", d2}, {"tail", roughness()}, {"decay_low", decay_low},
         {"decay_high", decay_high}, {"n_max", n_max}};
  }
  j["D"] = s.D;
  return j;
}

}  // namespace fdem::cli
