#pragma once
// Fourier shape spectrum D_n (docs/method.md §2.1–2.2): normalised amplitudes of the
// polar radius r(θ)/r0, n = 0..n_max (D_0 = 1 by normalisation).
#include <string>
#include <vector>

namespace fdem {

struct Spectrum {
  std::vector<double> D;  // D[n], n = 0..n_max; D[0] = 1
  int n_max() const { return static_cast<int>(D.size()) - 1; }
};

struct SpectrumLaw {
  double d3 = 0.0;        // irregularity
  double d2 = 0.0;        // elongation
  double tail = 0.0;      // roughness: D_n for 8 <= n <= n_max follows tail * (8/n)^2
  int n_max = 64;
};

// The study's law [2]: D_n = D3 (3/n)^2 for 3 <= n <= 7, D2 and the n >= 8 tail as given.
Spectrum spectrum_from_law(const SpectrumLaw& law);

// Reads "n D_n" per line ('#' comments, blank lines allowed). Throws std::runtime_error
// naming file, line and value for malformed lines, NaN, negative D_n or n out of range,
// and file and line for a NUL byte.
Spectrum read_spectrum_file(const std::string& path, int n_max = 64);

}  // namespace fdem
