#include "core/affine_neighbour_trigger.h"

#include <algorithm>

namespace fdem {

Eigen::Vector3d non_affine_displacement(const Eigen::Vector3d& x_now, const Eigen::Vector3d& x_build,
                                        const Eigen::Vector3d& lo_now, const Eigen::Vector3d& lo_build,
                                        const Eigen::Vector3d& stretch) {
  return x_now - (lo_now + stretch.cwiseProduct(x_build - lo_build));
}

double affine_trigger_distance(double skin, double cutoff_max, const Eigen::Vector3d& stretch) {
  const double m = std::min(1.0, stretch.minCoeff());
  return 0.5 * (skin - (1.0 - m) * cutoff_max);
}

}  // namespace fdem
