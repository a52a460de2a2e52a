#include "core/fourier_spectrum.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace fdem {

Spectrum spectrum_from_law(const SpectrumLaw& law) {
  if (law.n_max < 8) throw std::invalid_argument("spectrum: n_max must be >= 8");
  for (double v : {law.d2, law.d3, law.tail})
    if (!std::isfinite(v) || v < 0.0)
      throw std::invalid_argument(fmt::format("spectrum: D2, D3 and tail must be finite and >= 0 (got {})", v));
  Spectrum s;
  s.D.assign(law.n_max + 1, 0.0);
  s.D[0] = 1.0;
  s.D[2] = law.d2;
  for (int n = 3; n <= 7; ++n) s.D[n] = law.d3 * (3.0 / n) * (3.0 / n);
  for (int n = 8; n <= law.n_max; ++n) s.D[n] = law.tail * (8.0 / n) * (8.0 / n);
  return s;
}

Spectrum read_spectrum_file(const std::string& path, int n_max) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open spectrum file", path));
  Spectrum s;
  s.D.assign(n_max + 1, 0.0);
  s.D[0] = 1.0;
  std::string line;
  int lineno = 0, count = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream ls(line);
    std::string first;
    if (!(ls >> first)) continue;
    int n = 0;
    double d = 0.0;
    std::istringstream ls2(line);
    std::string extra;
    if (!(ls2 >> n >> d) || (ls2 >> extra))
      throw std::runtime_error(fmt::format("{}:{}: expected 'n D_n', got '{}'", path, lineno, line));
    if (n < 0 || n > n_max)
      throw std::runtime_error(fmt::format("{}:{}: mode n = {} outside 0..{}", path, lineno, n, n_max));
    if (!std::isfinite(d) || d < 0.0)
      throw std::runtime_error(fmt::format("{}:{}: D_{} = {} must be finite and >= 0", path, lineno, n, d));
    if (n == 0 && std::abs(d - 1.0) > 1e-12)
      throw std::runtime_error(fmt::format("{}:{}: D_0 must be 1 (normalised), got {}", path, lineno, d));
    s.D[n] = d;
    ++count;
  }
  if (count == 0) throw std::runtime_error(fmt::format("{}: no 'n D_n' lines", path));
  return s;
}

}  // namespace fdem
