#pragma once
// Whether a sheared sample has reached the critical state, and its state there
// (docs/loading_paths.md "Critical state"): over the last `window` of axial strain the
// least-squares slopes of ε_v and of q/p against ε_a (the dilatancy and the rate of the
// stress ratio) must both be below their thresholds; the critical values are the means
// over that window (curve_metrics.h's tail window, slope and mean).
#include <vector>

namespace fdem::study {

struct CriticalStateCriteria {
  // Δε_a at the end of the curve. The slope of q/p over 0.1 of strain scatters by ±0.3
  // between seeds of 2000 discs, over 0.2 by ±0.15 (docs/loading_paths.md).
  double window = 0.2;
  double max_dilatancy = 0.05;         // |dε_v/dε_a| below this
  double max_stress_ratio_rate = 0.2;  // |d(q/p)/dε_a| below this
};

struct CriticalStateEstimate {
  bool reached = false;
  double eps_from = 0, eps_to = 0;           // the window
  double dilatancy = 0, stress_ratio_rate = 0;  // the slopes over it
  double q_over_p = 0, p = 0, eps_v = 0;        // means over it
  int rows = 0;                                 // rows in it
};

// From the columns of a shear curve (equal lengths, ε_a increasing). Not reached, with
// rows = 0, if the curve is shorter than the window or has fewer than 3 rows in it.
CriticalStateEstimate estimate_critical_state(const std::vector<double>& eps_a, const std::vector<double>& eps_v,
                                              const std::vector<double>& q_over_p, const std::vector<double>& p,
                                              const CriticalStateCriteria& criteria = {});

// Void ratio e = (1 − φ)/φ of a sample of solid fraction φ0 at the start of shear and
// volumetric strain ε_v (compression positive) since: φ = φ0/(1 − ε_v), the solid area
// being constant.
double void_ratio(double solid_fraction_initial, double eps_v);

// The stiffness number κ = k_n/(p d t) of a sample of contact stiffness k_n (N/m), mean
// stress p, mean grain diameter d and thickness t: the inverse of the typical contact
// deflection over the grain size. Grains behave as rigid above about 1000.
double stiffness_number(double kn, double p, double diameter, double thickness);
inline constexpr double kRigidGrainStiffnessNumber = 1000;

}  // namespace fdem::study
