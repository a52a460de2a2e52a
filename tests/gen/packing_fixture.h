#pragma once
// Small packings for the pack/check tests, generated into a fresh temporary folder.
#include "core/fourier_spectrum.h"
#include "fourier_gen/packing.h"

#include "../core/temp_dir.h"
#include "../core/test_files.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fdem::test {

inline PackParams small_pack(int n, double d3, std::uint64_t seed) {
  PackParams p;
  p.n = n;
  SpectrumLaw law;
  law.d3 = d3;
  p.spectrum = spectrum_from_law(law);
  p.seed = seed;
  return p;
}

// Runs fourier_gen with `args`; returns its exit status, stdout+stderr in `output`. With
// `timeout_s` > 0 a run that hangs is killed after that many seconds (status 124), so a
// hostile input that hangs fails its test instead of the suite's time limit.
inline int run_fourier_gen(const std::string& args, std::string& output, const TempDir& tmp, int timeout_s = 0) {
  const std::string log = tmp / "cli.log";
  const std::string limit = timeout_s > 0 ? "timeout " + std::to_string(timeout_s) + " " : "";
  const int rc = std::system((limit + FOURIER_GEN_EXE + " " + args + " > " + log + " 2>&1").c_str());
  output = slurp(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace fdem::test
