#include "liggghts_plugin/sample_values.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdem {

double resolve_sample_value(const std::string& style, const std::string& key,
                            std::optional<double> given, std::optional<double> recorded,
                            const std::string& recorded_from) {
  if (given && !(std::isfinite(*given) && *given > 0.0))
    throw std::runtime_error(fmt::format("Illegal {} command: {} {} must be > 0", style, key,
                                         *given));
  if (given && recorded) {
    const double scale = std::max(std::fabs(*given), std::fabs(*recorded));
    if (std::fabs(*given - *recorded) > kSampleValueTolerance * scale)
      throw std::runtime_error(fmt::format(
          "Illegal {} command: {} {} contradicts the packing's {} {} ({}); leave the keyword "
          "out to use the packing's value", style, key, *given, key, *recorded, recorded_from));
    return *recorded;
  }
  if (given) return *given;
  if (recorded) return *recorded;
  throw std::runtime_error(fmt::format(
      "Illegal {} command: no {} known: the sample was not inserted with fdem/insert (nor "
      "read from a restart file that recorded its packing); give '{} VALUE'", style, key,
      key));
}

}  // namespace fdem
