#pragma once
// Published Fourier spectra of natural sands (fourier_gen/data/sands.json, docs/sand_presets.md):
// the measured D_2..D_8 of each sand, the exponent of its tail above mode 8, and where
// the numbers come from.
#include <array>
#include <string>
#include <vector>

#include "core/fourier_spectrum.h"

namespace fdem {

struct SandPreset {
  std::string name;
  std::array<double, 7> D{};  // D_2..D_8 as measured
  double decay_high = -2.0;   // β2: D_n = D_8 (n/8)^β2 for 8 < n <= n_max
  std::string citation;       // who measured the spectrum, and where it was read
  std::string source;         // what is measured and what is assumed

  double d(int n) const { return D.at(n - 2); }
};

// β1 of a sand: the least-squares slope of ln D_n against ln(n/3) over n = 3..7, the
// exponent of the law D_3 (n/3)^β1 closest to its measured modes (listing only: a preset
// gives its measured modes, not the fitted law).
double fitted_decay_low(const SandPreset& sand);

// The installed data file (DATADIR/fourierdem/sands.json beside the executable's
// BINDIR) when there is one, else the source tree's fourier_gen/data/sands.json.
std::string sand_presets_file();

// Reads a sands file. Throws std::runtime_error naming the file, the sand and the entry
// for a missing or malformed entry, an amplitude that is not finite and > 0, a decay that
// is not finite, or a name given twice (as find_sand compares names).
std::vector<SandPreset> read_sand_presets(const std::string& path);

// The sand called `name`, ignoring case, spaces, underscores and punctuation
// ("us_silica_1" is "US Silica #1"). Throws std::invalid_argument naming `name` and
// listing the known sands.
const SandPreset& find_sand(const std::vector<SandPreset>& sands, const std::string& name);
// The preset refers into `sands`: a temporary list would leave it dangling.
const SandPreset& find_sand(std::vector<SandPreset>&& sands, const std::string& name) = delete;

// The sand's spectrum up to n_max (>= 8): D_2..D_8 as measured, D_n = D_8 (n/8)^decay_high
// above.
Spectrum sand_spectrum(const SandPreset& sand, int n_max, double decay_high);

}  // namespace fdem
