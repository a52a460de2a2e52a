#include "liggghts_plugin/servo_oscillation.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fdem {

double ServoOscillationDetector::amplitude() const {
  if (errors_.size() < limits_.window) return 0.0;
  std::vector<double> a;
  a.reserve(errors_.size());
  for (double e : errors_) a.push_back(std::fabs(e));
  // The median, not the mean: a single slip event must not make a calm window look wild.
  std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
  return a[a.size() / 2];
}

bool ServoOscillationDetector::add(double relative_error) {
  errors_.push_back(relative_error);
  while (errors_.size() > limits_.window) errors_.pop_front();
  if (errors_.size() < limits_.window || limits_.window < 2) return false;
  std::size_t changes = 0;
  for (std::size_t k = 1; k < errors_.size(); ++k)
    changes += (errors_[k] > 0.0) != (errors_[k - 1] > 0.0);
  const double fraction = static_cast<double>(changes) / static_cast<double>(errors_.size() - 1);
  return fraction >= limits_.min_sign_changes && amplitude() >= limits_.min_amplitude;
}

}  // namespace fdem
