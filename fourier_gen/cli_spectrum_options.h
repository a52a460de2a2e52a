#pragma once
// The spectrum options shared by the subcommands that generate grains:
// --d3 [--d2 --tail --nmax] (the study's law) or --spectrum FILE, plus --r0, --points.
#include <CLI/CLI.hpp>
#include <string>

#include "core/fourier_spectrum.h"

namespace fdem::cli {

struct SpectrumOptions {
  double d3 = 0.0, d2 = 0.0, tail = 0.0;
  int n_max = 64;
  std::string spectrum_file;
  double r0 = 0.0065;
  int n_points = 128;
  CLI::Option* d3_opt = nullptr;
  CLI::Option* file_opt = nullptr;
  CLI::Option* r0_opt = nullptr;

  // Adds the options to `cmd`; `required` only documents that spectrum() will be called.
  void add_to(CLI::App* cmd, bool required);
  bool given() const { return d3_opt->count() > 0 || file_opt->count() > 0; }
  // From the law or the file; throws CLI::RequiredError if neither option was given.
  Spectrum spectrum() const;
};

}  // namespace fdem::cli
