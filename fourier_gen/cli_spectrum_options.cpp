#include "fourier_gen/cli_spectrum_options.h"

#include "fourier_gen/cli_output.h"

namespace fdem::cli {

void SpectrumOptions::add_to(CLI::App* cmd, bool required) {
  d3_opt = cmd->add_option("--d3", d3, "irregularity D3 of the study's law D_n = D3 (3/n)^2, 3 <= n <= 7")
               ->check(CLI::Range(0.0, 1.0));
  file_opt = cmd->add_option("--spectrum", spectrum_file, "spectrum file, 'n D_n' per line (instead of --d3)")
                 ->check(CLI::ExistingFile);
  d3_opt->excludes(file_opt);
  file_opt->excludes(d3_opt);
  cmd->add_option("--d2", d2, "elongation D2 (with --d3)")->check(CLI::Range(0.0, 1.0))->needs(d3_opt);
  cmd->add_option("--tail", tail, "roughness: D_n = tail (8/n)^2 for n >= 8 (with --d3)")
      ->check(CLI::Range(0.0, 1.0))->needs(d3_opt);
  cmd->add_option("--nmax", n_max, "highest harmonic")->check(CLI::Range(8, 64))->capture_default_str();
  r0_opt = cmd->add_option("--r0", r0, "mean radius r0 (m)")->check(length_m())->capture_default_str();
  cmd->add_option("--points", n_points, "contour points N")->check(CLI::Range(16, 4096))->capture_default_str();
  if (required) d3_opt->description(d3_opt->get_description() + " (this or --spectrum is required)");
}

Spectrum SpectrumOptions::spectrum() const {
  if (!given()) throw CLI::RequiredError("--d3 or --spectrum");
  if (file_opt->count() > 0) return read_spectrum_file(spectrum_file, n_max);
  SpectrumLaw law;
  law.d3 = d3;
  law.d2 = d2;
  law.tail = tail;
  law.n_max = n_max;
  return spectrum_from_law(law);
}

}  // namespace fdem::cli
