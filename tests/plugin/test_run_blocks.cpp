// fdem/run_blocks's steady condition on a variable whose change per block is known: x =
// exp(−t/τ) at t = step·dt, so over block k of N steps it changes at the rate
// (e^{−(k−1)Ndt/τ} − e^{−kNdt/τ}) / (N dt), and the blocks must end at the first k > 1
// where that falls below RATE, on one rank and on two. An empty box: every run lasts a
// fraction of a second.
#include "run_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using fdem::test::run_driver;
using fdem::test::slurp;
using fdem::test::work_dir;
using fdem::test::write_text;

constexpr int kSteps = 10;
constexpr double kDt = 0.001, kTau = 0.05;

const char* const kScript = R"(units si
atom_style granular
atom_modify map array sort 0 0
boundary p p f
newton off
region cell block 0 1 0 1 -0.02 0.02 units box
create_box 1 cell
timestep 0.001
variable x equal exp(-step*dt/0.05)
variable one equal 1
thermo 10
fdem/run_blocks 10 max 100 until one ${steady} log ${side}
)";

// The first block after which x changed at less than `rate` per unit time.
int analytic_last_block(double rate) {
  for (int k = 2;; ++k)
    if ((std::exp(-(k - 1) * kSteps * kDt / kTau) - std::exp(-k * kSteps * kDt / kTau)) / (kSteps * kDt) < rate)
      return k;
}

struct Blocks {
  int exit_code = -1;
  std::string log;
};

Blocks run_blocks(const std::string& name, const std::string& steady, int ranks) {
  const std::string dir = work_dir("run_blocks");
  const std::string script = dir + "/in.run_blocks";
  write_text(script, kScript);
  const std::string log = dir + "/" + name + ".log";
  const auto r = run_driver(script, {{"steady", steady}, {"side", dir + "/" + name + ".side"}}, ranks, log, 60);
  return {r.exit_code, slurp(log)};
}

std::string ended_after(int blocks) {
  return "fdem/run_blocks: v_one is non-zero after " + std::to_string(blocks) + " blocks (step " +
         std::to_string(blocks * kSteps) + ")";
}

}  // namespace

TEST(RunBlocks, SteadyEndsTheBlocksWhenTheVariableChangesSlowerThanTheRate) {
  for (const int ranks : {1, 2})
    for (const double rate : {1.0, 0.1}) {
      const int k = analytic_last_block(rate);
      ASSERT_GT(k, 5);
      const Blocks b = run_blocks("rate" + std::to_string(rate), "steady x " + std::to_string(rate), ranks);
      ASSERT_EQ(b.exit_code, 0) << b.log;
      EXPECT_NE(b.log.find(ended_after(k)), std::string::npos) << "rate " << rate << ", " << ranks << " ranks\n" << b.log;
    }
}

TEST(RunBlocks, WithoutSteadyOrAtRateZeroTheVariableAloneEndsThem) {
  for (const std::string steady : {"", "steady x 0"}) {
    const Blocks b = run_blocks("none", steady, 1);
    ASSERT_EQ(b.exit_code, 0) << b.log;
    EXPECT_NE(b.log.find(ended_after(1)), std::string::npos) << "'" << steady << "'\n" << b.log;
  }
}

TEST(RunBlocks, ABlockLimitReachedWhileNotSteadySaysSo) {
  const Blocks b = run_blocks("limit", "steady x 1e-9", 1);
  EXPECT_NE(b.exit_code, 0);
  EXPECT_NE(b.log.find("did not converge: v_one is still 0 or v_x not steady after 100 blocks of 10 steps"),
            std::string::npos) << b.log;
}

TEST(RunBlocks, ABadSteadyClauseIsRefusedNamingIt) {
  for (const auto& [steady, message] :
       {std::pair{"steady x -1", "steady RATE = '-1' must be a number >= 0"},
        std::pair{"steady x fast", "steady RATE = 'fast' must be a number >= 0"},
        std::pair{"steady nothing 1", "steady 'nothing' is not an equal-style variable"}}) {
    const Blocks b = run_blocks("bad", steady, 1);
    EXPECT_NE(b.exit_code, 0) << steady;
    EXPECT_NE(b.log.find(message), std::string::npos) << steady << "\n" << b.log;
  }
}
