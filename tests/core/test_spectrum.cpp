// The spectrum law (three bands and their decays), the spectrum-file reader, the rule
// that refuses a spectrum random phases could make invalid, and the contour point count.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <random>

#include "core/fourier_contour.h"
#include "core/fourier_spectrum.h"
#include "core/polygon.h"
#include "error_of.h"
#include "temp_dir.h"
#include "test_files.h"

using namespace fdem;

namespace {
// `text` as the spectrum file of `dir`.
std::string spectrum_file(const fdem::test::TempDir& dir, const std::string& text) {
  const std::string p = dir / "spectrum.txt";
  fdem::test::write_text(p, text);
  return p;
}
std::string error_of(const std::string& text) {
  const fdem::test::TempDir dir("spec");
  try {
    read_spectrum_file(spectrum_file(dir, text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Spectrum, StudyLaw) {
  SpectrumLaw law;
  law.d3 = 0.12;
  law.d2 = 0.03;
  law.d8 = 0.01;
  const Spectrum s = spectrum_from_law(law);
  ASSERT_EQ(s.n_max(), 64);
  EXPECT_EQ(s.D[0], 1.0);
  EXPECT_EQ(s.D[1], 0.0);
  EXPECT_DOUBLE_EQ(s.D[2], 0.03);
  for (int n = 3; n <= 7; ++n) EXPECT_NEAR(s.D[n], std::pow(2.0, -2 * std::log2(n / 3.0) + std::log2(0.12)), 1e-15);
  EXPECT_DOUBLE_EQ(s.D[8], 0.01);
  EXPECT_DOUBLE_EQ(s.D[16], 0.01 / 4);
  law.d3 = -0.1;
  EXPECT_THROW(spectrum_from_law(law), std::invalid_argument);
}

TEST(Spectrum, FileRoundTrip) {
  const fdem::test::TempDir dir("spec");
  const Spectrum s = read_spectrum_file(spectrum_file(dir, "# measured\n0 1\n3 0.1   # comment\n\n5 0.02\n"));
  EXPECT_DOUBLE_EQ(s.D[3], 0.1);
  EXPECT_DOUBLE_EQ(s.D[5], 0.02);
  EXPECT_EQ(s.D[4], 0.0);
}

TEST(Spectrum, MalformedFilesNameLineAndValue) {
  EXPECT_NE(error_of("3 0.1\n4 abc\n").find(":2:"), std::string::npos);
  EXPECT_NE(error_of("3 0.1 7\n").find(":1:"), std::string::npos);
  EXPECT_NE(error_of("99 0.1\n").find("n = 99"), std::string::npos);
  EXPECT_NE(error_of("3 -0.1\n").find("D_3"), std::string::npos);
  EXPECT_NE(error_of("0 2\n").find("D_0"), std::string::npos);
  EXPECT_NE(error_of("# nothing\n").find("no 'n D_n'"), std::string::npos);
  EXPECT_THROW(read_spectrum_file("/nonexistent/spectrum.txt"), std::runtime_error);
}

// A mode listed twice was silently the last value: now refused with both lines.
TEST(Spectrum, ModeGivenTwiceIsRefusedWithBothLines) {
  const std::string e = error_of("# law\n3 0.1\n4 0.05\n3 0.2\n");
  EXPECT_NE(e.find(":4: mode n = 3 given twice"), std::string::npos) << e;
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  // Whole tokens only, CRLF accepted.
  EXPECT_NE(error_of("3.5 0.1\n").find(":1: mode '3.5'"), std::string::npos);
  EXPECT_NE(error_of("3 0.1x\n").find(":1: D_n '0.1x'"), std::string::npos);
  EXPECT_NE(error_of("3 nan\n").find("D_3 = nan"), std::string::npos);
  EXPECT_EQ(error_of("0 1\r\n3 0.1\r\n"), "");
}

// Issue 26 part 3, item 3: a NUL byte ended the line where it stood, so "3 0.1<NUL>9"
// gave D_3 = 0.1 without a word. Refused with file and line, in a comment too.
TEST(Spectrum, NulByteIsRefusedNamingFileAndLine) {
  const fdem::test::TempDir dir("spec");
  const std::string path = spectrum_file(dir, std::string("0 1\n3 0.1\0" "9\n5 0.02\n", 19));
  try {
    read_spectrum_file(path);
    FAIL() << "a NUL byte was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":2: a NUL byte at column 6: not a text line");
  }
  EXPECT_NE(error_of(std::string("3 0.1 # \0\n", 10)).find(":1: a NUL byte at column 9"), std::string::npos);
}

// The defaults (β1 = β2 = −2) must give the law as it was first written, bit for bit: the
// study regenerates its committed packings and compares their D_n exactly.
TEST(Spectrum, DefaultDecaysGiveTheStudysLawBitForBit) {
  for (const double d3 : {0.0, 0.02, 0.06, 0.12, 0.18, 0.1234567}) {
    for (const double d8 : {0.0, 0.01, 0.0187}) {
      SpectrumLaw law;
      law.d3 = d3;
      law.d2 = 0.07;
      law.d8 = d8;
      const Spectrum s = spectrum_from_law(law);
      EXPECT_EQ(s.D[2], 0.07);
      for (int n = 3; n <= 7; ++n) EXPECT_EQ(s.D[n], d3 * (3.0 / n) * (3.0 / n)) << "D3 " << d3 << " n " << n;
      for (int n = 8; n <= 64; ++n) EXPECT_EQ(s.D[n], d8 * (8.0 / n) * (8.0 / n)) << "D8 " << d8 << " n " << n;
    }
  }
}

TEST(Spectrum, DecaysSetEachBandAsTheLaw) {
  SpectrumLaw law;
  law.d2 = 0.14;
  law.d3 = 0.1;
  law.d8 = 0.018;
  law.decay_low = -1.6;
  law.decay_high = -1.0;
  law.n_max = 40;
  const Spectrum s = spectrum_from_law(law);
  ASSERT_EQ(s.n_max(), 40);
  EXPECT_EQ(s.D[1], 0.0);
  EXPECT_EQ(s.D[2], 0.14);
  EXPECT_EQ(s.D[3], 0.1);
  EXPECT_EQ(s.D[8], 0.018);
  for (int n = 3; n <= 7; ++n) EXPECT_NEAR(s.D[n], 0.1 * std::exp(-1.6 * std::log(n / 3.0)), 1e-16) << n;
  for (int n = 8; n <= 40; ++n) EXPECT_NEAR(s.D[n], 0.018 * 8.0 / n, 1e-16) << n;
  // A slower decay keeps more amplitude at high n than the default's.
  law.decay_low = law.decay_high = -2.0;
  const Spectrum d = spectrum_from_law(law);
  EXPECT_GT(s.D[7], d.D[7]);
  EXPECT_GT(s.D[40], d.D[40]);
}

TEST(Spectrum, BadLawValuesAreNamed) {
  using test::error_of;
  SpectrumLaw law;
  law.d2 = -0.1;
  EXPECT_NE(error_of([&] { spectrum_from_law(law); }).find("D2 = -0.1"), std::string::npos);
  law = SpectrumLaw{};
  law.d8 = NAN;
  EXPECT_NE(error_of([&] { spectrum_from_law(law); }).find("D8 = nan"), std::string::npos);
  law = SpectrumLaw{};
  law.decay_low = NAN;
  EXPECT_NE(error_of([&] { spectrum_from_law(law); }).find("decay_low (beta1) = nan"), std::string::npos);
  law = SpectrumLaw{};
  law.decay_high = INFINITY;
  EXPECT_NE(error_of([&] { spectrum_from_law(law); }).find("decay_high (beta2) = inf"), std::string::npos);
}

namespace {
Spectrum modes(std::initializer_list<std::pair<int, double>> given, int n_max = 64) {
  Spectrum s;
  s.D.assign(n_max + 1, 0.0);
  s.D[0] = 1.0;
  for (const auto& [n, d] : given) s.D[n] = d;
  return s;
}
}  // namespace

TEST(Spectrum, ASpectrumRandomPhasesCouldMakeInvalidIsRefusedNamingTheModes) {
  const std::string e = test::error_of([] { require_valid_for_random_phases(modes({{2, 0.6}, {3, 0.3}, {5, 0.15}})); });
  EXPECT_NE(e.find("D2 0.6 + D3 0.3 + D5 0.15 = 1.0500"), std::string::npos) << e;
  EXPECT_NE(e.find("1 - 1.0500 = -0.0500 at theta = 0"), std::string::npos) << e;
  // Many modes: those above 8 as one band with its sum.
  SpectrumLaw law;
  law.d2 = 0.5;
  law.d3 = 0.2;
  law.d8 = 0.1;
  const std::string band = test::error_of([&] { require_valid_for_random_phases(spectrum_from_law(law)); });
  EXPECT_NE(band.find("D2 0.5 + D3 0.2 + D4 0.1125"), std::string::npos) << band;
  EXPECT_NE(band.find(" + D8 0.1 + D9..D64 "), std::string::npos) << band;
  EXPECT_NO_THROW(require_valid_for_random_phases(modes({{2, 0.6}, {3, 0.3}, {5, 0.0999}})));
}

// Below the bound, the phases that bring the troughs together, the worst a grain can
// draw, still give r > 0, and the contour at increasing angles is then simple.
TEST(Spectrum, BelowTheBoundEveryPhaseDrawGivesASimpleContour) {
  const Spectrum s = modes({{2, 0.5}, {3, 0.3}, {8, 0.1}, {64, 0.09}});
  ASSERT_NO_THROW(require_valid_for_random_phases(s));
  GrainShape g{s, std::vector<double>(s.D.size(), M_PI)};
  EXPECT_NEAR(min_normalised_radius(g).value, 1.0 - 0.99, 1e-12);
  EXPECT_TRUE(polygon_is_simple(grain_contour(g, 1.0, default_contour_points(s))));
  std::mt19937_64 rng(5);
  for (int k = 0; k < 50; ++k) EXPECT_TRUE(polygon_is_simple(grain_contour(random_grain_shape(s, rng), 1.0, 512)));
}

TEST(Spectrum, ContourPointsFollowTheHighestMode) {
  SpectrumLaw law;
  law.d3 = 0.12;
  const Spectrum study = spectrum_from_law(law);  // D_n = 0 above 7
  EXPECT_EQ(highest_mode(study), 7);
  EXPECT_EQ(default_contour_points(study), 128);
  EXPECT_EQ(highest_mode(modes({})), 0);
  EXPECT_EQ(default_contour_points(modes({})), 128);
  law.d8 = 0.01;
  const Spectrum rough = spectrum_from_law(law);
  EXPECT_EQ(highest_mode(rough), 64);
  EXPECT_EQ(default_contour_points(rough), 512);
  EXPECT_EQ(min_contour_points(rough), 129);
  EXPECT_NO_THROW(require_contour_points(rough, 129, "--points"));
  const std::string e = test::error_of([&] { require_contour_points(rough, 128, "--points"); });
  EXPECT_NE(e.find("--points 128 is too few"), std::string::npos) << e;
  EXPECT_NE(e.find("highest mode n = 64"), std::string::npos) << e;
  EXPECT_NE(e.find("default for this spectrum is 512"), std::string::npos) << e;
}
