#pragma once
// Detection of a stress servo that has lost control of its axis (fix fdem/biaxial): a
// gain too high for the sample's stiffness makes the box overshoot the target stress
// at every evaluation, so the error alternates in sign with an amplitude that grows until
// the rate limit caps it. A servo that merely lags (consolidation from a loose state, slip
// events in shear) keeps one sign for many evaluations, and is not flagged. LIGGGHTS-free.
#include <cstddef>
#include <deque>

namespace fdem {

struct OscillationLimits {
  std::size_t window = 16;        // servo evaluations looked at
  double min_sign_changes = 0.75; // fraction of consecutive pairs in the window that change sign
  double min_amplitude = 0.05;    // median |σ/target − 1| over the window
};

class ServoOscillationDetector {
 public:
  explicit ServoOscillationDetector(const OscillationLimits& limits = {}) : limits_(limits) {}
  // Adds the relative error σ/target − 1 of one evaluation; true when the last `window`
  // evaluations change sign at least min_sign_changes of the time and their median
  // |error| is at least min_amplitude.
  bool add(double relative_error);
  // The median |error| of the current window (0 before it is full), for messages.
  double amplitude() const;
  void reset() { errors_.clear(); }

 private:
  OscillationLimits limits_;
  std::deque<double> errors_;
};

}  // namespace fdem
