#pragma once
// Outlines with known geometry shared by the tests of shape measures and of own grains.
#include <cmath>

#include "core/polygon.h"

namespace fdem::test {

// A five-pointed star of 10 vertices: tips at radius `tip`, valleys at radius `valley`.
inline Polygon star(double tip, double valley) {
  Polygon p;
  for (int k = 0; k < 10; ++k) {
    const double a = 2 * M_PI * k / 10, r = k % 2 == 0 ? tip : valley;
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

}  // namespace fdem::test
