// One case of the speed×accuracy sweep (sweep_case.h): what each knob's value changes,
// the status of a failed case by kind, the loop time of a log, awk's number format, and
// whether a CSV has the case already.
#include "postproc/study/sweep_case.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

using namespace fdem::study;
using Vars = std::vector<std::pair<std::string, std::string>>;

TEST(StudySweepCase, EachKnobSetsItsSetting) {
  const SweepSettings circles = sweep_settings("circles", "0.005", "400");
  EXPECT_EQ(circles.d_min, "0.005");
  EXPECT_EQ(circles.vars, (Vars{{"strain_rate", "1.00117"}, {"servo_gain_shear", "120"}}));
  EXPECT_EQ(sweep_settings("dt_safety", "0.5", "400").vars, (Vars{{"strain_rate", "1.00117"}, {"dt_safety", "0.5"}}));
  EXPECT_EQ(sweep_settings("rate", "1e-2", "400").vars, (Vars{{"strain_rate", "14.9429"}, {"max_inertial", "0.1"}}));
  EXPECT_EQ(sweep_settings("n_grains", "8000", "400").n_grains, "8000");
  const SweepSettings integrator = sweep_settings("integrator", "3", "400");
  EXPECT_EQ(integrator.n_grains, "2000");
  EXPECT_EQ(integrator.vars.back(), (std::pair<std::string, std::string>{"integrator", "multisphere"}));
  EXPECT_EQ(sweep_settings("integrator", "2", "400").vars.back().second, "rigid2d");
  EXPECT_THROW(sweep_settings("colour", "1", "400"), std::invalid_argument);
  EXPECT_EQ(sweep_knob("dt_safety").values.front(), "0.2");  // the default first
  EXPECT_EQ(sweep_knob("dt_safety").reference, "0.05");
}

TEST(StudySweepCase, AFailedCaseIsNamedByTheKindOfItsError) {
  EXPECT_EQ(solver_failure_status(""), "killed or timed out");
  EXPECT_EQ(solver_failure_status("ERROR: fix fdem/dtcrit: dt 2e-5 exceeds the critical step"),
            "unstable: dt above critical");
  EXPECT_EQ(solver_failure_status("ERROR: fdem/biaxial: the servo oscillates"), "servo oscillation");
  EXPECT_EQ(solver_failure_status("ERROR: fix fdem/quasistatic: not quasi-static (I = 0.02)"), "not quasi-static");
  EXPECT_EQ(solver_failure_status("ERROR: Lost atoms: original 400 current 399"), "lost body");
  EXPECT_EQ(solver_failure_status("ERROR on proc 0: Neighbor list overflow, boost neigh_modify one"), "unstable");
  EXPECT_EQ(solver_failure_status("ERROR: consolidation did not converge"), "consolidation did not converge");
  EXPECT_EQ(solver_failure_status("ERROR: Cannot open file x, y"), "error: Cannot open file x y");
  EXPECT_EQ(pack_failure_status("grain 3 keeps too little of its shape\n"), "refused: too few circles");
  EXPECT_EQ(pack_failure_status("reading\nfourier_gen pack: Error: bad, value\n"), "pack failed: fourier_gen pack: Error: bad value");
}

TEST(StudySweepCase, TheLastLoopTimeOfALogAndAwksNumbers) {
  const auto loop = last_loop_time("Loop time of 1.5 on 1 procs for 100 steps with 4 atoms\n"
                                   "Loop time of 12.25 on 1 procs for 5000 steps with 400 atoms\n");
  ASSERT_TRUE(loop);
  EXPECT_EQ(loop->seconds, "12.25");
  EXPECT_EQ(loop->steps, "5000");
  EXPECT_FALSE(last_loop_time("no loop\n"));
  EXPECT_EQ(awk_print(12.0), "12");
  EXPECT_EQ(awk_print(12.25 * 0.987654321), "12.0988");
}

TEST(StudySweepCase, ACaseInTheCsvIsFoundByItsNumbers) {
  const std::string csv = "knob,value,d3,seed,n_grains,ranks\nrate,6.7e-4,0.12,1,400,1\n";
  EXPECT_TRUE(sweep_csv_has_case(csv, {"rate", "6.7e-4", "0.12", "1", "400"}));
  EXPECT_TRUE(sweep_csv_has_case(csv, {"rate", "0.00067", "0.120", "1", "400"}));  // compared as numbers
  EXPECT_FALSE(sweep_csv_has_case(csv, {"rate", "6.7e-4", "0", "1", "400"}));
}
