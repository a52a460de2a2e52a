#include "core/fourier_spectrum.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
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
  std::vector<int> line_of(n_max + 1, 0);  // where each mode was given, 0 = not yet
  std::string line;
  int lineno = 0, count = 0;
  while (std::getline(in, line)) {
    ++lineno;
    // The number parsers stop at a NUL: "3 0.1<NUL>9" would read as D_3 = 0.1.
    const auto nul = line.find('\0');
    if (nul != std::string::npos)
      throw std::runtime_error(fmt::format("{}:{}: a NUL byte at column {}: not a text line", path, lineno, nul + 1));
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF
    std::istringstream ls(line);
    std::string n_text, d_text, extra;
    if (!(ls >> n_text)) continue;
    if (!(ls >> d_text) || (ls >> extra))
      throw std::runtime_error(fmt::format("{}:{}: expected 'n D_n', got '{}'", path, lineno, line));
    // Whole tokens only: "3.5" is not a mode, "0.1x" not a value.
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(n_text.c_str(), &end, 10);
    if (*end != '\0' || errno == ERANGE)
      throw std::runtime_error(fmt::format("{}:{}: mode '{}' is not a whole number", path, lineno, n_text));
    errno = 0;
    const double d = std::strtod(d_text.c_str(), &end);
    if (*end != '\0')
      throw std::runtime_error(fmt::format("{}:{}: D_n '{}' is not a number", path, lineno, d_text));
    if (n < 0 || n > n_max)
      throw std::runtime_error(fmt::format("{}:{}: mode n = {} outside 0..{}", path, lineno, n, n_max));
    if (!std::isfinite(d) || d < 0.0 || errno == ERANGE)
      throw std::runtime_error(fmt::format("{}:{}: D_{} = {} must be finite and >= 0", path, lineno, n, d_text));
    if (n == 0 && std::abs(d - 1.0) > 1e-12)
      throw std::runtime_error(fmt::format("{}:{}: D_0 must be 1 (normalised), got {}", path, lineno, d));
    if (line_of[n] != 0)
      throw std::runtime_error(fmt::format("{}:{}: mode n = {} given twice (D_{} = {} here, {} on line {})", path,
                                           lineno, n, n, d_text, s.D[n], line_of[n]));
    line_of[n] = lineno;
    s.D[n] = d;
    ++count;
  }
  if (count == 0) throw std::runtime_error(fmt::format("{}: no 'n D_n' lines", path));
  return s;
}

}  // namespace fdem
