#pragma once
// Summary figures of a packing, printed by `fourier_gen pack` and `fourier_gen check`.
#include "core/polygon.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace fdem {

struct Distribution {
  double min = 0, max = 0, mean = 0, std = 0;
  double lo = 0, width = 0;  // histogram bins [lo + k·width, lo + (k+1)·width)
  std::vector<int> counts;
};

// Histogram with `bins` equal bins over [lo, hi] (values outside are counted in the
// end bins); min/max/mean/std of all values.
Distribution distribution(const std::vector<double>& values, double lo, double hi, int bins);

// Orientation of each polygon's major principal axis of its second moment of area,
// in (−π/2, π/2], and how anisotropic that tensor is, (λ1 − λ2)/(λ1 + λ2).
struct AxisOrientation {
  double angle = 0.0;
  double elongation = 0.0;
};
AxisOrientation principal_axis(const Polygon& poly);

// Isotropy of axial directions φ_i: a = 2|⟨e^{2iφ}⟩| (the a of
// E(φ) = (1/2π)[1 + a cos 2(φ − φ0)], as for the contact fabric), its direction φ0, the
// Rayleigh test p-value ≈ exp(−N R²) with R = a/2 (p small ⇒ not isotropic) and the
// expected a of N isotropic directions, 2·sqrt(π/(4N)).
struct Isotropy {
  int n = 0;
  double a = 0, direction = 0, rayleigh_p = 1, a_isotropic_noise = 0;
};
Isotropy axial_isotropy(const std::vector<double>& angles);

nlohmann::json to_json(const Distribution& d);
nlohmann::json to_json(const Isotropy& i);

}  // namespace fdem

namespace fdem {
// "lo-hi: count" lines of a histogram, values multiplied by `scale` (e.g. 1e3 for mm).
std::string histogram_text(const Distribution& d, double scale, int precision = 2);
}  // namespace fdem
