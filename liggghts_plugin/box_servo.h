#pragma once
// LIGGGHTS-free pieces of the periodic box control (fix fdem/biaxial): the stress servo
// and the affine map of a point when a periodic axis changes size.
namespace fdem {

struct ServoSettings {
  double target = 0.0;    // target stress (Pa, compression positive), > 0
  double gain = 0.0;      // strain rate per unit relative stress error (1/s)
  double max_rate = 0.0;  // |strain rate| limit (1/s)
};

// Logarithmic strain rate (dL/dt)/L of a periodic axis that drives its compression-
// positive stress `sigma` towards the target: too little stress shrinks the axis.
double servo_strain_rate(const ServoSettings& s, double sigma);

// Position of a point after the axis [lo, lo+L) becomes [lo_new, lo_new+L_new): the
// point keeps its fractional coordinate.
double affine_map(double x, double lo, double L, double lo_new, double L_new);

}  // namespace fdem
