#include "liggghts_plugin/box_servo.h"

#include <algorithm>

namespace fdem {

double servo_strain_rate(const ServoSettings& s, double sigma) {
  const double rate = s.gain * (sigma - s.target) / s.target;
  return std::clamp(rate, -s.max_rate, s.max_rate);
}

double affine_map(double x, double lo, double L, double lo_new, double L_new) {
  return lo_new + (x - lo) / L * L_new;
}

}  // namespace fdem
