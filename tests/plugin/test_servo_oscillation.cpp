// The servo-oscillation rule of fix fdem/biaxial on error histories whose answer is known:
// a period-2 overshoot above the amplitude limit is flagged after one window; a lagging
// servo (one sign), small noise and isolated slip events are not.
#include "liggghts_plugin/servo_oscillation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using fdem::OscillationLimits;
using fdem::ServoOscillationDetector;

TEST(ServoOscillation, AlternatingOvershootIsFlaggedOnceTheWindowIsFull) {
  ServoOscillationDetector d;
  const OscillationLimits limits;
  for (std::size_t k = 0; k + 1 < limits.window; ++k)
    EXPECT_FALSE(d.add(k % 2 ? 0.2 : -0.2)) << "flagged before the window is full, k = " << k;
  EXPECT_TRUE(d.add(limits.window % 2 ? -0.2 : 0.2));
  EXPECT_NEAR(d.amplitude(), 0.2, 1e-12);
}

TEST(ServoOscillation, GrowingOscillationIsFlagged) {
  ServoOscillationDetector d;
  bool flagged = false;
  for (int k = 0; k < 64 && !flagged; ++k) flagged = d.add((k % 2 ? 1 : -1) * 0.01 * std::pow(1.2, k));
  EXPECT_TRUE(flagged);
}

TEST(ServoOscillation, LaggingServoOfOneSignIsNotFlagged) {
  // Consolidation from a loose state: σ far below the target for a long time.
  ServoOscillationDetector d;
  for (int k = 0; k < 200; ++k) EXPECT_FALSE(d.add(-1.0 + 0.004 * k));
}

TEST(ServoOscillation, SmallAlternatingNoiseIsNotFlagged) {
  // A servo holding the target within 1 %, crossing it at every evaluation.
  ServoOscillationDetector d;
  for (int k = 0; k < 200; ++k) EXPECT_FALSE(d.add(k % 2 ? 0.01 : -0.01));
}

TEST(ServoOscillation, IsolatedSlipEventsAreNotFlagged) {
  // Large excursions now and then, between which the error drifts slowly.
  ServoOscillationDetector d;
  for (int k = 0; k < 400; ++k) {
    const double e = (k % 50 == 0) ? -0.3 : 0.005 * std::sin(0.05 * k);
    EXPECT_FALSE(d.add(e)) << "k = " << k;
  }
}

TEST(ServoOscillation, ResetForgetsTheHistory) {
  ServoOscillationDetector d;
  for (int k = 0; k < 15; ++k) d.add(k % 2 ? 0.2 : -0.2);
  d.reset();
  EXPECT_FALSE(d.add(0.2));
  EXPECT_DOUBLE_EQ(d.amplitude(), 0.0);
}

}  // namespace
