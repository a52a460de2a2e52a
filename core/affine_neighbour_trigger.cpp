#include "core/affine_neighbour_trigger.h"

#include <algorithm>

namespace fdem {

double affine_trigger_distance(double skin, double cutoff_max, const Eigen::Vector3d& stretch) {
  const double m = std::min(1.0, stretch.minCoeff());
  return 0.5 * (skin - (1.0 - m) * cutoff_max);
}

}  // namespace fdem
