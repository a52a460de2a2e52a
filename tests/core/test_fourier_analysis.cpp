// analysis(generate(D)) recovers D_n; validity checks of the generator.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/fourier_analysis.h"
#include "core/fourier_contour.h"

using namespace fdem;

namespace {
GrainShape grain(double d3, std::uint64_t seed) {
  SpectrumLaw law;
  law.d3 = d3;
  std::mt19937_64 rng(seed);
  return random_grain_shape(spectrum_from_law(law), rng);
}
}  // namespace

TEST(FourierAnalysis, ExactAboutThePolarCentre) {
  // Rays at θ_i hit the vertices exactly, so the DFT returns the generating D_n, δ_n.
  for (std::uint64_t seed : {1, 2, 3}) {
    const GrainShape g = grain(0.12, seed);
    const ContourAnalysis a = analyze_contour_about(grain_contour_polar(g, 0.0065), {0, 0});
    EXPECT_NEAR(a.r0, 0.0065, 1e-15);
    for (int n = 1; n <= 64; ++n) {
      EXPECT_NEAR(a.shape.spectrum.D[n], g.spectrum.D[n], 1e-12) << "n = " << n;
      if (g.spectrum.D[n] > 0) EXPECT_NEAR(std::remainder(a.shape.phase[n] - g.phase[n], 2 * M_PI), 0.0, 1e-9);
    }
  }
}

// Re-centring on the area centroid moves the origin by s. To first order in s, the radius
// seen from the new origin is r(α) − s cos(α−φ) − (r'/r) s sin(α−φ); the last term moves
// amplitude from mode n to n ± 1, so |ΔD_m| ≤ (s / 2r0) [(m−1) D_{m−1} + (m+1) D_{m+1}]
// (mode 1 also absorbs the shift itself, which is why the centroid makes D_1 ≈ 0). On
// top of that, rays no longer pass through vertices: the chord error is ≤ (Δθ)²/8 times
// the radius of curvature scale, about 3e-4 (1 + Σ n² D_n) r0; we allow 2e-3 for it.
TEST(FourierAnalysis, RecoversSpectrumAfterRecentring) {
  for (double d3 : {0.06, 0.12, 0.18}) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const GrainShape g = grain(d3, seed);
      const Polygon polar = grain_contour_polar(g, 1.0);
      const double s = polygon_properties(polar).centroid.norm();
      const ContourAnalysis a = analyze_contour(grain_contour(g, 1.0));
      EXPECT_LT(a.origin.norm(), 1e-12);
      const auto& D = g.spectrum.D;
      for (int m = 2; m <= 63; ++m) {
        const double tol = 0.5 * s * ((m - 1) * D[m - 1] + (m + 1) * D[m + 1]) + 2e-3;
        EXPECT_NEAR(a.shape.spectrum.D[m], D[m], tol) << "D3 " << d3 << " seed " << seed << " m " << m;
      }
      EXPECT_LT(a.shape.spectrum.D[1], s + 2e-3);
      EXPECT_NEAR(a.r0, 1.0, 2e-3 + s * s);
    }
  }
}

TEST(FourierAnalysis, DiscIsACircle) {
  const Polygon p = grain_contour(grain(0.0, 5), 0.0065);
  for (const Vec2& v : p) EXPECT_NEAR(v.norm(), 0.0065, 1e-15);
  const ContourAnalysis a = analyze_contour(p);
  for (int n = 1; n <= 64; ++n) EXPECT_LT(a.shape.spectrum.D[n], 1e-12);
}

TEST(FourierAnalysis, InvalidSpectrumNamesValueAndMode) {
  Spectrum s;
  s.D.assign(65, 0.0);
  s.D[0] = 1.0;
  s.D[2] = 1.3;  // r = 1 + 1.3 cos(2θ − δ) < 0 somewhere
  std::mt19937_64 rng(1);
  const GrainShape g = random_grain_shape(s, rng);
  EXPECT_LT(min_normalised_radius(g).value, 0.0);
  try {
    grain_contour(g, 0.0065);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mode n = 2"), std::string::npos) << e.what();
  }
  // Σ D_n ≥ 1 is allowed when r(θ) stays positive (the sum bound is sufficient only).
  s.D[2] = 0.0;
  s.D[3] = 0.6;
  s.D[6] = 0.45;
  std::mt19937_64 rng2(1);
  GrainShape h = random_grain_shape(s, rng2);
  h.phase[3] = 0.0, h.phase[6] = 0.0;  // r = 0.55 + 0.6c + 0.9c², c = cos 3θ: min 0.45
  EXPECT_GT(min_normalised_radius(h).value, 0.0);
  EXPECT_NO_THROW(grain_contour(h, 1.0));
}

TEST(FourierAnalysis, RejectsOriginOutsideAndBadNmax) {
  const Polygon p = grain_contour(grain(0.12, 1), 1.0);
  EXPECT_THROW(analyze_contour_about(p, {5.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(analyze_contour(p, 128, 65), std::invalid_argument);
}

// With a tail to n = 64 the default contour has 8 points per wavelength of mode 64
// (default_contour_points: 512). About the polar centre its radii give back every D_n
// exactly; the written, re-centred contour gives them back within twice the first-order
// shift of RecoversSpectrumAfterRecentring (its second-order terms are not small for the
// many modes of the tail: 1.06 times the first-order bound was seen) plus 2e-4 for the chords. The study's 128 points
// cannot: mode 64 sits at their Nyquist frequency and half of it is lost.
TEST(FourierAnalysis, RecoversTheSpectrumToMode64WithTheDefaultPointCount) {
  SpectrumLaw law;
  law.d2 = 0.14;
  law.d3 = 0.1;
  law.d8 = 0.018;
  law.decay_low = -1.7;
  law.decay_high = -1.5;
  const Spectrum spectrum = spectrum_from_law(law);
  const int N = default_contour_points(spectrum);
  ASSERT_EQ(N, 512);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(seed);
    const GrainShape g = random_grain_shape(spectrum, rng);
    const Polygon polar = grain_contour_polar(g, 1.0, N);
    const ContourAnalysis exact = analyze_contour_about(polar, {0, 0}, N, 64);
    for (int n = 1; n <= 64; ++n) EXPECT_NEAR(exact.shape.spectrum.D[n], g.spectrum.D[n], 1e-12) << n;
    const double s = polygon_properties(polar).centroid.norm();
    const ContourAnalysis a = analyze_contour(grain_contour(g, 1.0, N), N, 64);
    const auto& D = g.spectrum.D;
    for (int m = 2; m <= 64; ++m) {
      const double next = m < 64 ? (m + 1) * D[m + 1] : 0.0;
      EXPECT_NEAR(a.shape.spectrum.D[m], D[m], s * ((m - 1) * D[m - 1] + next) + 2e-4) << "seed " << seed << " m " << m;
    }
    const ContourAnalysis coarse = analyze_contour_about(grain_contour_polar(g, 1.0, 128), {0, 0}, 128, 64);
    EXPECT_GT(std::abs(coarse.shape.spectrum.D[64] - D[64]), 1e-3 * D[64]) << seed;
  }
}
