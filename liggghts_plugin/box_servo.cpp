#include "liggghts_plugin/box_servo.h"

#include <algorithm>

namespace fdem {

double StressServo::update(double sigma, double elapsed) {
  if (s_.loose_rate > 0.0 && sigma < kLoadBearingFraction * s_.target) return -s_.loose_rate;
  const double error = (sigma - s_.target) / s_.target;
  if (s_.integral_time > 0.0)
    integral_ = std::clamp(integral_ + s_.gain * error * elapsed / s_.integral_time,
                           -s_.max_rate, s_.max_rate);  // bounded: no wind-up
  return std::clamp(s_.gain * error + integral_, -s_.max_rate, s_.max_rate);
}

double affine_map(double x, double lo, double L, double lo_new, double L_new) {
  return lo_new + (x - lo) / L * L_new;
}

}  // namespace fdem
