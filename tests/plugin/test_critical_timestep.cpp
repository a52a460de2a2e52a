#include "liggghts_plugin/critical_timestep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

TEST(CriticalTimestep, TranslationalLimitOfOneContact) {
  // A disc (I = m r²/2) with one contact at its rim: rotation gives
  // 2 sqrt(I / (k r²)) = 2 sqrt(m / (2k)) < 2 sqrt(m / k), so rotation decides.
  const double m = 0.35, r = 6.5e-3, k = 4e8;
  fdem::ClumpContacts c{m, 0.5 * m * r * r, {r}};
  EXPECT_NEAR(fdem::clump_critical_timestep(c, k, 0), 2.0 * std::sqrt(m / (2 * k)), 1e-15);
  // A contact through the centre does not load rotation: translation decides.
  c.lever_arms = {0.0};
  EXPECT_NEAR(fdem::clump_critical_timestep(c, k, 0), 2.0 * std::sqrt(m / k), 1e-15);
}

TEST(CriticalTimestep, MoreContactsGiveSmallerStep) {
  fdem::ClumpContacts c{0.35, 1e-5, {4e-3, 5e-3}};
  const double two = fdem::clump_critical_timestep(c, 4e8, 0);
  c.lever_arms.push_back(6e-3);
  EXPECT_LT(fdem::clump_critical_timestep(c, 4e8, 0), two);
}

TEST(CriticalTimestep, MinimumContactsApplyToLoosePackings) {
  fdem::ClumpContacts c{0.35, 0.5 * 0.35 * 4e-5, {}};
  EXPECT_TRUE(std::isinf(fdem::clump_critical_timestep(c, 4e8, 0)));
  const double dt = fdem::clump_critical_timestep(c, 4e8, 4);
  // Four contacts at the equivalent disc radius: rotation 2 sqrt(I/(4 k r²)).
  const double r2 = 2.0 * c.inertia / c.mass;
  EXPECT_NEAR(dt, 2.0 * std::sqrt(c.inertia / (4 * 4e8 * r2)), 1e-15);
}

TEST(CriticalTimestep, RejectsNonPositiveInput) {
  EXPECT_THROW(fdem::clump_critical_timestep({0.0, 1.0, {}}, 4e8, 1), std::invalid_argument);
  EXPECT_THROW(fdem::clump_critical_timestep({1.0, 1.0, {}}, 0.0, 1), std::invalid_argument);
}

}  // namespace
