#pragma once
// How the case-list reports print a number and an interval: 4 significant digits, "n/a"
// for a value that could not be computed, "no interval" for one that has none (n < 2).
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace fdem::study {

inline std::string report_number(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "n/a"; }

inline std::string report_interval(double low, double high) {
  return std::isfinite(low) && std::isfinite(high) ? fmt::format("[{:.4g}, {:.4g}]", low, high) : "no interval";
}

}  // namespace fdem::study
