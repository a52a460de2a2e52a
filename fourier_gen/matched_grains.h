#pragma once
// pack --match (docs/method.md §5.1): a packing whose grains follow the per-grain
// descriptor distribution of traced grains (the rows of analyze --image --grains), not
// just its mean, and the two-sample Kolmogorov–Smirnov tests that compare the two.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/fourier_spectrum.h"
#include "core/two_sample_ks.h"
#include "fourier_gen/packing.h"

namespace fdem {

// The usable rows of a per-grain CSV, in file order: each one's spectrum and r0.
struct MatchRows {
  std::string path;
  // D_0 = 1; D_1 = 0, since a row's D1 is the offset of its outline's centroid from the
  // descriptor's centre, not shape; D_2..D_nmax as measured.
  std::vector<Spectrum> spectra;
  std::vector<double> r0;     // in the image's units: only r0 / mean r0 is used
  int merged_left_out = 0;    // rows with merged = 1
  int n_max = 0;              // the highest D column
};

// The lowest highest-mode a rows file must have: the KS tests run over D2..D8.
constexpr int kMatchedModes = 8;
// The highest it may have: pack's --nmax range, whose grains take 8 n_max contour points.
constexpr int kMaxMatchedMode = 64;

// Reads the rows of `path` (analyze --image --grains, or any CSV with columns r0, merged
// and D2..D_nmax; grain, if present, names a row). Throws std::runtime_error "PATH: ..."
// or "PATH:LINE: ..." naming the column and value for: a missing or unreadable file; a
// missing r0 or merged column; D columns that end below D8 or above D64, or leave one out
// between D2 and the highest; a D_n that is not a finite number >= 0; an r0 that is not a finite
// number > 0; a merged that is neither 0 nor 1; a row whose amplitudes sum to >= 1 (no
// phase draw may then give a contour, require_valid_for_random_phases); no row left
// with merged = 0.
MatchRows read_match_rows(const std::string& path);

// n spectra: grain i takes the spectrum of a row drawn uniformly, with replacement, from
// a stream of `seed` alone (same seed, same rows).
std::vector<Spectrum> draw_grain_spectra(const MatchRows& rows, int n, std::uint64_t seed);

// What the Voronoi packer can be told of the rows' sizes: a range of r0. The packer puts
// its smallest grain at the range's low end and caps grains at its high end, so the
// range is mean_radius × [min, max] of the rows' r0 / mean r0; the sizes in between are
// the tessellation's, not the rows'.
struct RadiusRange {
  double min = 0, max = 0;
};
RadiusRange matched_radius_range(const MatchRows& rows, double mean_radius);

// The mean of the spectra: packing.json's record of the D_n used.
Spectrum mean_spectrum(const std::vector<Spectrum>& spectra);

// One KS test between the rows and the packing's grains.
struct MatchTest {
  std::string quantity;  // "D2" .. "D8", "relative_r0" (r0 / mean r0 of its own sample)
  KsResult ks;
  double mean_rows = 0, mean_generated = 0;
};

// D2..D8 and r0 / mean r0 of the rows against those of the packing's grains, each grain's
// contour measured as analyze measures a traced outline (analyze_contour: about
// descriptor_centre, 128 angles, analyze's default), so both samples are measured alike.
std::vector<MatchTest> compare_with_rows(const MatchRows& rows, const PackedSample& s);

// packing.json's "match" entry, and the report's lines.
nlohmann::json match_json(const MatchRows& rows, const RadiusRange& range, double mean_radius,
                          const std::vector<MatchTest>& tests);
std::string match_text(const MatchRows& rows, const RadiusRange& range, double mean_radius,
                       const std::vector<MatchTest>& tests);

}  // namespace fdem
