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

// The spectrum law of docs/method.md §2.2, three bands:
//   D_2 = d2,   D_n = d3 (n/3)^decay_low for 3 <= n <= 7,   D_n = d8 (n/8)^decay_high for 8 <= n <= n_max.
// The defaults (d2 = d8 = 0, both decays -2) are the study's law D_n = D3 (3/n)^2.
struct SpectrumLaw {
  double d3 = 0.0;           // irregularity: D_3
  double d2 = 0.0;           // elongation: D_2
  double d8 = 0.0;           // roughness: D_8, the start of the tail
  double decay_low = -2.0;   // β1, the exponent of modes 3..7
  double decay_high = -2.0;  // β2, the exponent of modes 8..n_max
  int n_max = 64;
};

// Throws std::invalid_argument naming the value if an amplitude is negative or not
// finite, a decay is not finite, or n_max < 8.
Spectrum spectrum_from_law(const SpectrumLaw& law);

// Sets D[n] = amplitude (n/first)^decay for first <= n <= last (the law's bands, also
// the tail above a measured D_8). Decay -2 is evaluated as amplitude (first/n)(first/n),
// the study's original form, so that its spectra, and the packings made from them,
// stay the same to the last bit.
void set_power_law_band(Spectrum& s, int first, int last, double amplitude, double decay);

// Reads "n D_n" per line ('#' comments, blank lines allowed). Throws std::runtime_error
// naming file, line and value for malformed lines, NaN, negative D_n or n out of range,
// and file and line for a NUL byte.
Spectrum read_spectrum_file(const std::string& path, int n_max = 64);

// Every grain draws its phases δ_n uniformly and independently, so some grains come
// arbitrarily close to the aligned phases δ_n = π, where r(0)/r0 = 1 − Σ_{n≥1} D_n. A
// spectrum gives a valid contour (r(θ) > 0, hence star-shaped and simple) for every
// phase draw if and only if Σ D_n < 1. Throws std::invalid_argument otherwise, naming
// the modes and their sum.
void require_valid_for_random_phases(const Spectrum& s);

// The highest mode with D_n != 0 (0 for a disc).
int highest_mode(const Spectrum& s);

// Contour points needed by a spectrum: N > 2 n (Nyquist) for its highest mode n, or the
// N radii do not determine the modes; the default gives that mode 8 points per
// wavelength, and never fewer than the study's 128.
int min_contour_points(const Spectrum& s);
int default_contour_points(const Spectrum& s);

// Throws std::invalid_argument naming `option`, the count and the highest mode if
// n_points < min_contour_points(s).
void require_contour_points(const Spectrum& s, int n_points, const std::string& option);

}  // namespace fdem
