#include "core/rotation_tracking.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace fdem;

TEST(RotationTracking, WrapAngleIsHalfOpen) {
  EXPECT_DOUBLE_EQ(wrap_angle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrap_angle(-M_PI), M_PI);
  EXPECT_NEAR(wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * M_PI, 1e-15);
}

TEST(RotationTracking, QuaternionAboutZ) {
  for (double phi : {-3.0, -1.0, 0.0, 0.5, 3.1}) {
    EXPECT_NEAR(planar_angle_from_quaternion(std::cos(phi / 2), std::sin(phi / 2)), phi, 1e-14);
    // −q is the same rotation.
    EXPECT_NEAR(planar_angle_from_quaternion(-std::cos(phi / 2), -std::sin(phi / 2)), phi, 1e-14);
  }
}

TEST(RotationTracking, UnwrapsAcrossPlusMinusPi) {
  // Body 7 turns +0.4 rad per evaluation from 2.9 rad through +π several times; body 3
  // turns −0.3 rad per evaluation from −3.0 through −π. Input angles are wrapped.
  RotationTracker tracker;
  const int steps = 40;
  for (int k = 0; k <= steps; ++k)
    tracker.update({7, 3}, {wrap_angle(2.9 + 0.4 * k), wrap_angle(-3.0 - 0.3 * k)});
  EXPECT_NEAR(tracker.accumulated(7), 0.4 * steps, 1e-12);
  EXPECT_NEAR(tracker.accumulated(3), -0.3 * steps, 1e-12);
  EXPECT_GT(tracker.accumulated(7), 2 * M_PI);  // more than a full turn is kept
}

TEST(RotationTracking, MatchesBodiesByIdAcrossPeriodicWrapAndRankMigration) {
  // A body crossing a periodic boundary is re-wrapped to the other side of the cell and
  // usually migrates to another rank: it then arrives in a different position of the
  // input. Its orientation is untouched by the wrap, and the tracker matches by id.
  std::vector<std::int64_t> ids = {100, 101, 102, 103, 104};
  std::vector<double> rate = {0.05, -0.11, 0.2, 0.0, -0.37};
  RotationTracker tracker;
  std::mt19937 rng(4);
  const int steps = 60;
  for (int k = 0; k <= steps; ++k) {
    std::vector<std::size_t> order(ids.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<std::int64_t> these_ids;
    std::vector<double> angles;
    for (std::size_t i : order) {
      these_ids.push_back(ids[i]);
      angles.push_back(wrap_angle(1.0 + rate[i] * k));
    }
    tracker.update(these_ids, angles);
  }
  std::vector<double> acc;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_NEAR(tracker.accumulated(ids[i]), rate[i] * steps, 1e-12);
    acc.push_back(tracker.accumulated_by_id().at(ids[i]));
  }
  double sum = 0;
  for (double r : rate) sum += (r * steps) * (r * steps);
  EXPECT_NEAR(rotation_mobility(acc), std::sqrt(sum / 5), 1e-12);
}

TEST(RotationTracking, ResetStartsFromZero) {
  RotationTracker tracker;
  tracker.update({1}, {0.0});
  tracker.update({1}, {1.0});
  tracker.reset();
  tracker.update({1}, {1.5});
  tracker.update({1}, {1.7});
  EXPECT_NEAR(tracker.accumulated(1), 0.2, 1e-15);
  EXPECT_EQ(tracker.accumulated(2), 0.0);
}

TEST(RotationTracking, MismatchedInputIsAnError) {
  RotationTracker tracker;
  EXPECT_THROW(tracker.update({1, 2}, {0.0}), std::invalid_argument);
}
