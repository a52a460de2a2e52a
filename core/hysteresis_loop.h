#pragma once
// Energy of one closed stress–strain loop of a cyclic test and its hysteretic damping
// ratio (docs/loading_paths.md "Cyclic"). LIGGGHTS-free.
#include <Eigen/Core>

#include <vector>

namespace fdem {

struct HysteresisLoop {
  double dissipated = 0.0;  // W_d = ∮ q dε, the loop's area (> 0 for a clockwise loop)
  double stored = 0.0;      // W_s = ½·q_s·ε_s, the secant's elastic energy at the amplitude
  double damping_ratio = 0.0;  // D = W_d / (4π W_s); NaN if W_s is not > 0
  double strain_min = 0.0, strain_max = 0.0;
  double stress_min = 0.0, stress_max = 0.0;
};

// The loop through `points` (x: strain ε, y: stress q, in the order of the test, closed
// from the last point back to the first), compression positive. The secant joins the
// points of largest and smallest strain: ε_s and q_s are half its strain and stress
// ranges, so that a linear viscoelastic loop gives its loss tangent over 2. Needs at
// least 3 points (throws std::invalid_argument otherwise).
HysteresisLoop hysteresis_loop(const std::vector<Eigen::Vector2d>& points);

}  // namespace fdem
