#include "core/rotation_tracking.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fdem {

double wrap_angle(double angle) {
  double a = std::remainder(angle, 2.0 * M_PI);  // in [−π, π]
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

double planar_angle_from_quaternion(double w, double z) {
  return wrap_angle(2.0 * std::atan2(z, w));
}

void RotationTracker::reset() {
  last_angle_.clear();
  accumulated_.clear();
}

void RotationTracker::update(const std::vector<std::int64_t>& ids,
                             const std::vector<double>& angles) {
  if (ids.size() != angles.size())
    throw std::invalid_argument("RotationTracker::update: " + std::to_string(ids.size()) +
                                " ids but " + std::to_string(angles.size()) + " angles");
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto last = last_angle_.find(ids[k]);
    if (last == last_angle_.end()) {
      last_angle_[ids[k]] = angles[k];
      accumulated_[ids[k]] = 0.0;
      continue;
    }
    accumulated_[ids[k]] += wrap_angle(angles[k] - last->second);
    last->second = angles[k];
  }
}

double RotationTracker::accumulated(std::int64_t id) const {
  const auto it = accumulated_.find(id);
  return it == accumulated_.end() ? 0.0 : it->second;
}

double RotationTracker::accumulated_at(std::int64_t id, double angle) const {
  const auto last = last_angle_.find(id);
  if (last == last_angle_.end()) return 0.0;
  return accumulated(id) + wrap_angle(angle - last->second);
}

double rotation_mobility(const std::vector<double>& accumulated_rotations) {
  if (accumulated_rotations.empty()) return 0.0;
  double sum = 0.0;
  for (double d : accumulated_rotations) sum += d * d;
  return std::sqrt(sum / static_cast<double>(accumulated_rotations.size()));
}

}  // namespace fdem
