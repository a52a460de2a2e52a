#include "fourier_gen/matched_grains.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>

#include "core/csv_table.h"
#include "core/fourier_analysis.h"

namespace fdem {

namespace {

// The highest n of the header's "Dn" columns (0 if none).
int highest_d_column(const CsvTable& t) {
  static const std::regex d_column("D([0-9]+)");
  int highest = 0;
  std::smatch m;
  for (const std::string& name : t.header)
    if (std::regex_match(name, m, d_column)) highest = std::max(highest, std::stoi(m[1]));
  return highest;
}

std::string row_name(const CsvTable& t, std::size_t row) {
  return t.has("grain") ? fmt::format("grain {:g}", t.at(row, "grain")) : fmt::format("row {}", row + 1);
}

double mean_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }

std::vector<double> relative(std::vector<double> v) {
  const double mean = mean_of(v);
  for (double& x : v) x /= mean;
  return v;
}

// The values on a grid of 1e-9. A grain gives back its row's D_n to round-off (~1e-12):
// without the grid, a value many rows share (a synthetic rows file's D8 = 0.01 in every
// row) would face the grains' copies spread by round-off about it, and KS would see a
// step of the whole sample where there is none.
std::vector<double> tied_to_round_off(std::vector<double> v) {
  for (double& x : v) x = std::round(x * 1e9) * 1e-9;
  return v;
}

}  // namespace

MatchRows read_match_rows(const std::string& path) {
  CsvReadOptions opt;
  opt.allow_non_finite = true;  // a NaN D_n is refused below, naming its column and row
  const CsvTable t = read_csv_table(path, opt, {"r0", "merged"});
  MatchRows rows;
  rows.path = path;
  rows.n_max = highest_d_column(t);
  if (rows.n_max < kMatchedModes)
    throw CsvError(path, 1, fmt::format("the D columns end at D{}: --match needs D2..D{} at least (analyze --image "
                                        "--grains writes D1..D<nmax>)", rows.n_max, kMatchedModes));
  if (rows.n_max > kMaxMatchedMode)
    throw CsvError(path, 1, fmt::format("the D columns run to D{}: pack takes n_max <= {} (write the rows with analyze "
                                        "--nmax {} or less)", rows.n_max, kMaxMatchedMode, kMaxMatchedMode));
  for (int n = 2; n <= rows.n_max; ++n)
    if (!t.has(fmt::format("D{}", n)))
      throw CsvError(path, 1, fmt::format("missing column 'D{}' (the D columns run to D{})", n, rows.n_max));
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const int line = t.lines[k];
    const double merged = t.at(k, "merged");
    if (merged != 0 && merged != 1)
      throw CsvError(path, line, fmt::format("{}: merged = {} must be 0 or 1", row_name(t, k), merged));
    if (merged == 1) {
      ++rows.merged_left_out;
      continue;
    }
    const double r0 = t.at(k, "r0");
    if (!(std::isfinite(r0) && r0 > 0))
      throw CsvError(path, line, fmt::format("{}: r0 = {} must be a finite number > 0", row_name(t, k), r0));
    Spectrum s;
    s.D.assign(rows.n_max + 1, 0.0);
    s.D[0] = 1.0;
    for (int n = 2; n <= rows.n_max; ++n) {
      const double d = t.at(k, fmt::format("D{}", n));
      if (!(std::isfinite(d) && d >= 0))
        throw CsvError(path, line, fmt::format("{}: D{} = {} must be a finite number >= 0", row_name(t, k), n, d));
      s.D[n] = d;
    }
    try {
      require_valid_for_random_phases(s);
    } catch (const std::invalid_argument& e) {
      throw CsvError(path, line, fmt::format("{}: {}", row_name(t, k), e.what()));
    }
    rows.spectra.push_back(std::move(s));
    rows.r0.push_back(r0);
  }
  if (rows.spectra.empty())
    throw CsvError(path, 0, fmt::format("no usable row: {} rows, {} of them merged = 1 (left out)", t.rows.size(),
                                        rows.merged_left_out));
  return rows;
}

std::vector<Spectrum> draw_grain_spectra(const MatchRows& rows, int n, std::uint64_t seed) {
  // Its own stream, apart from those of the seeds and the phases (packing.cpp).
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), 0x6d617463u};
  std::mt19937_64 rng(seq);
  std::uniform_int_distribution<std::size_t> row(0, rows.spectra.size() - 1);
  std::vector<Spectrum> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) out.push_back(rows.spectra[row(rng)]);
  return out;
}

RadiusRange matched_radius_range(const MatchRows& rows, double mean_radius) {
  const std::vector<double> rel = relative(rows.r0);
  const auto [lo, hi] = std::minmax_element(rel.begin(), rel.end());
  return {mean_radius * *lo, mean_radius * *hi};
}

Spectrum mean_spectrum(const std::vector<Spectrum>& spectra) {
  Spectrum mean;
  mean.D.assign(spectra.front().D.size(), 0.0);
  for (const Spectrum& s : spectra)
    for (std::size_t n = 0; n < s.D.size(); ++n) mean.D[n] += s.D[n] / spectra.size();
  return mean;
}

std::vector<MatchTest> compare_with_rows(const MatchRows& rows, const PackedSample& s) {
  std::vector<std::vector<double>> measured(kMatchedModes + 1);
  std::vector<double> r0;
  for (const PackedGrain& g : s.grains) {
    const ContourAnalysis a = analyze_contour(g.frame_contour, 128, kMatchedModes);
    for (int n = 2; n <= kMatchedModes; ++n) measured[n].push_back(a.shape.spectrum.D[n]);
    r0.push_back(a.r0);
  }
  const auto test = [](std::string quantity, const std::vector<double>& a, const std::vector<double>& b) {
    return MatchTest{std::move(quantity), two_sample_ks(tied_to_round_off(a), tied_to_round_off(b)), mean_of(a),
                     mean_of(b)};
  };
  std::vector<MatchTest> tests;
  for (int n = 2; n <= kMatchedModes; ++n) {
    std::vector<double> from_rows;
    for (const Spectrum& sp : rows.spectra) from_rows.push_back(sp.D[n]);
    tests.push_back(test(fmt::format("D{}", n), from_rows, measured[n]));
  }
  tests.push_back(test("relative_r0", relative(rows.r0), relative(r0)));
  return tests;
}

nlohmann::json match_json(const MatchRows& rows, const RadiusRange& range, double mean_radius,
                          const std::vector<MatchTest>& tests) {
  nlohmann::json ks = nlohmann::json::array();
  for (const MatchTest& t : tests)
    ks.push_back({{"quantity", t.quantity}, {"statistic", t.ks.statistic}, {"p_value", t.ks.p_value},
                  {"n", t.ks.n}, {"m", t.ks.m}, {"rejects_at_5_percent", t.ks.rejects(0.05)},
                  {"mean_rows", t.mean_rows}, {"mean_generated", t.mean_generated}});
  return {{"rows_file", rows.path}, {"rows_used", rows.spectra.size()}, {"merged_left_out", rows.merged_left_out},
          {"n_max", rows.n_max}, {"mean_radius", mean_radius}, {"radius_range", {range.min, range.max}},
          {"ks", ks}};
}

std::string match_text(const MatchRows& rows, const RadiusRange& range, double mean_radius,
                       const std::vector<MatchTest>& tests) {
  std::string out = fmt::format(
      "matched to {}: {} rows ({} merged left out), D2..D{} of a row drawn per grain; r0 in [{:.4f}, {:.4f}] mm = "
      "{:.4f} mm x the rows' r0/mean range (the sizes inside it are the tessellation's)\n"
      "two-sample Kolmogorov-Smirnov, rows vs the grains' traced descriptors:\n",
      rows.path, rows.spectra.size(), rows.merged_left_out, rows.n_max, range.min * 1e3, range.max * 1e3,
      mean_radius * 1e3);
  for (const MatchTest& t : tests)
    out += fmt::format("  {:<11} D {:.4f}  p {:.4f}  n {} m {}  {}  (mean {:.5f} rows, {:.5f} generated)\n", t.quantity,
                       t.ks.statistic, t.ks.p_value, t.ks.n, t.ks.m,
                       t.ks.rejects(0.05) ? "rejects at 5 %" : "does not reject at 5 %", t.mean_rows,
                       t.mean_generated);
  return out;
}

}  // namespace fdem
