#include "core/fourier_spectrum.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace fdem {

Spectrum spectrum_from_law(const SpectrumLaw& law) {
  if (law.n_max < 8) throw std::invalid_argument(fmt::format("spectrum: n_max = {} must be >= 8", law.n_max));
  using Named = std::initializer_list<std::pair<const char*, double>>;
  for (const auto& [name, v] : Named{{"D2", law.d2}, {"D3", law.d3}, {"D8", law.d8}})
    if (!std::isfinite(v) || v < 0.0)
      throw std::invalid_argument(fmt::format("spectrum: {} = {} must be finite and >= 0", name, v));
  for (const auto& [name, v] : Named{{"decay_low (beta1)", law.decay_low}, {"decay_high (beta2)", law.decay_high}})
    if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("spectrum: {} = {} must be finite", name, v));
  Spectrum s;
  s.D.assign(law.n_max + 1, 0.0);
  s.D[0] = 1.0;
  s.D[2] = law.d2;
  set_power_law_band(s, 3, 7, law.d3, law.decay_low);
  set_power_law_band(s, 8, law.n_max, law.d8, law.decay_high);
  return s;
}

void set_power_law_band(Spectrum& s, int first, int last, double amplitude, double decay) {
  for (int n = first; n <= last; ++n) {
    const double ratio = static_cast<double>(first) / n;
    s.D[n] = decay == -2.0 ? amplitude * ratio * ratio : amplitude * std::pow(static_cast<double>(n) / first, decay);
  }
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

namespace {

// "D2 0.6 + D3 0.3 + ...": every mode with D_n > 0, or, when there are many, the modes up
// to 8 one by one and those above as one band with its sum.
std::string amplitude_terms(const Spectrum& s) {
  std::vector<int> modes;
  for (int n = 1; n <= s.n_max(); ++n)
    if (s.D[n] > 0.0) modes.push_back(n);
  std::string text;
  const auto add = [&text](const std::string& term) { text += (text.empty() ? "" : " + ") + term; };
  double band = 0.0;
  int band_first = 0, band_last = 0;
  for (int n : modes) {
    if (modes.size() <= 10 || n <= 8) {
      add(fmt::format("D{} {:.4g}", n, s.D[n]));
    } else {
      band += s.D[n];
      band_last = n;
      if (band_first == 0) band_first = n;
    }
  }
  if (band_first != 0) add(fmt::format("D{}..D{} {:.4g}", band_first, band_last, band));
  return text;
}

}  // namespace

void require_valid_for_random_phases(const Spectrum& s) {
  double sum = 0.0;
  for (int n = 1; n <= s.n_max(); ++n) sum += s.D[n];
  if (sum < 1.0) return;
  throw std::invalid_argument(fmt::format(
      "spectrum refused: {} = {:.4f}, a sum of amplitudes >= 1: the phases are random per grain, and where they "
      "align (every delta_n = pi) r(theta)/r0 = 1 - {:.4f} = {:.4f} at theta = 0, so some grains would not be "
      "contours; reduce the amplitudes so that their sum is below 1",
      amplitude_terms(s), sum, sum, 1.0 - sum));
}

int highest_mode(const Spectrum& s) {
  for (int n = s.n_max(); n >= 1; --n)
    if (s.D[n] != 0.0) return n;
  return 0;
}

int min_contour_points(const Spectrum& s) { return 2 * highest_mode(s) + 1; }

int default_contour_points(const Spectrum& s) { return std::max(128, 8 * highest_mode(s)); }

void require_contour_points(const Spectrum& s, int n_points, const std::string& option) {
  if (n_points >= min_contour_points(s)) return;
  const int n = highest_mode(s);
  throw std::invalid_argument(fmt::format(
      "{} {} is too few contour points for the spectrum's highest mode n = {} (D_{} = {:.4g}): need more than "
      "2 x {} = {} (Nyquist); the default for this spectrum is {}",
      option, n_points, n, n, s.D[n], n, 2 * n, default_contour_points(s)));
}

}  // namespace fdem
