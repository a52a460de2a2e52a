#pragma once
// LIGGGHTS-free pieces of the periodic box control (fix fdem/biaxial): the stress servo
// and the affine map of a point when a periodic axis changes size.
namespace fdem {

struct ServoSettings {
  double target = 0.0;         // target stress (Pa, compression positive), > 0
  double gain = 0.0;           // strain rate per unit relative stress error (1/s)
  double max_rate = 0.0;       // |strain rate| limit (1/s)
  double integral_time = 0.0;  // PI integral time (s); 0: proportional only
  double loose_rate = 0.0;     // |strain rate| while the axis carries no load (1/s); 0: off
};

// An axis "carries load" once its stress reaches this fraction of the target. Below it
// the grains of a loose packing barely touch, the servo's proportional rate sits at its
// limit whatever the gain, and every step until contact is idle: loose_rate closes the
// gaps at a rate the servo could not hold near the target (docs/fix_fdem_biaxial.md,
// "Loose start").
inline constexpr double kLoadBearingFraction = 0.01;

// Proportional–integral servo on the logarithmic strain rate (dL/dt)/L of a periodic
// axis, driving its compression-positive stress towards the target: too little stress
// shrinks the axis. The integral term removes the steady error a purely proportional
// servo keeps while the sample dilates at a steady rate (biaxial shear).
class StressServo {
 public:
  explicit StressServo(const ServoSettings& s = {}) : s_(s) {}
  // Rate for the stress `sigma` measured now, `elapsed` seconds after the last call:
  // -loose_rate below the load-bearing fraction of the target (if loose_rate > 0, and
  // without integrating), else the PI rate within ±max_rate.
  double update(double sigma, double elapsed);
  double integral() const { return integral_; }
  void set_integral(double value) { integral_ = value; }  // restart
  const ServoSettings& settings() const { return s_; }

 private:
  ServoSettings s_;
  double integral_ = 0.0;  // accumulated integral rate (1/s), bounded by max_rate
};

// Position of a point after the axis [lo, lo+L) becomes [lo_new, lo_new+L_new): the
// point keeps its fractional coordinate.
double affine_map(double x, double lo, double L, double lo_new, double L_new);

}  // namespace fdem
