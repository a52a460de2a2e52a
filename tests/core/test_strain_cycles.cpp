#include "core/strain_cycles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

// A strain-driven run of 2 cycles of amplitude A on an elastic-viscous response sampled
// every step: the direction turns at ±A, each cycle closes at ε = 0 going up, and the row
// carries the loop and the drop of p.
TEST(StrainCycles, TurnsAtTheAmplitudeAndClosesEachCycle) {
  const double A = 1e-3, de = 1e-5, E = 1e8;
  fdem::StrainCycles cycles(A, 2);
  double eps = 0.0, p = 1e6;
  int turns = 0, last = +1;
  std::int64_t step = 0;
  while (cycles.direction() != 0 && step < 100000) {
    cycles.add_sample(eps, p, E * eps + 1e3 * cycles.direction());  // a loop of width 2e3 Pa
    if (cycles.strain_reached(eps, step, 0.0)) {
      EXPECT_NEAR(cycles.row().excess_pore_pressure, 1e6 - p, 1e-9);
    }
    if (cycles.direction() != last && cycles.direction() != 0) ++turns;
    last = cycles.direction() == 0 ? last : cycles.direction();
    eps += cycles.direction() * de;
    p -= 10.0;
    ++step;
  }
  ASSERT_EQ(cycles.rows().size(), 2u);
  EXPECT_EQ(turns, 4);
  for (const fdem::CycleRow& r : cycles.rows()) {
    EXPECT_NEAR(r.loop.strain_max, A, de);
    EXPECT_NEAR(r.loop.strain_min, -A, de);
    // Upper branch going up, lower going down: W_d = 1e3 Pa · 4A, less a step at each turn.
    EXPECT_NEAR(r.loop.dissipated, 1e3 * 4 * A, 1e3 * 10 * de);
    EXPECT_GT(r.loop.damping_ratio, 0.0);
  }
  EXPECT_EQ(cycles.rows()[1].cycle, 2);
  const std::string csv = fdem::cycles_csv(cycles.rows());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "cycle,step,eps_a_min,eps_a_max,q_min,q_max,p,excess_pore_pressure,eps_v,"
            "dissipated_energy,stored_energy,damping_ratio");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
}

TEST(StrainCycles, ANonPositiveAmplitudeOrCountIsRefused) {
  EXPECT_THROW(fdem::StrainCycles(0.0, 1), std::invalid_argument);
  EXPECT_THROW(fdem::StrainCycles(-1e-3, 1), std::invalid_argument);
  EXPECT_THROW(fdem::StrainCycles(1e-3, 0), std::invalid_argument);
  try {
    fdem::StrainCycles(1e-3, -2);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-2"), std::string::npos);
  }
}
