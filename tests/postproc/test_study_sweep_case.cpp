// One case of the speed×accuracy sweep (sweep_case.h): what each knob's value changes,
// the status of a failed case by kind, the loop time of a log, awk's number format,
// whether a CSV has the case already, and whole cases with stand-in programs (the row,
// the shared packing, a refused packing, a committed row not run again).
#include "postproc/study/sweep_case.h"

#include "temp_dir.h"  // tests/core

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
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
  const SweepSettings ranks = sweep_settings("ranks", "4", "400");
  EXPECT_EQ(ranks.n_grains, "8000");
  EXPECT_EQ(ranks.ranks, 4);
  EXPECT_EQ(sweep_settings("dt_safety", "0.5", "400").ranks, 1);
  EXPECT_THROW(sweep_settings("colour", "1", "400"), std::invalid_argument);
  EXPECT_EQ(sweep_knob("dt_safety").values.front(), "0.3");  // the default first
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

namespace {

// A build tree of stand-ins: fourier_gen pack (refuses d_min 0.3 as too few circles),
// liggghts_fdem (a shear.csv, two Loop time lines; fails at dt_safety 1.0 with the
// critical-step error; writes the folder it ran in) and fdem_metrics (one row).
struct SweepFixture : ::testing::Test {
  fdem::test::TempDir tmp{"sweep_case"};
  void SetUp() override {
    write(tmp / "b/fourier_gen/fourier_gen", R"SH(#!/usr/bin/env bash
while [[ $# -gt 0 ]]; do case $1 in --out) out=$2; shift 2;; --d-min) dmin=$2; shift 2;; *) shift;; esac; done
if [[ $dmin == 0.3 ]]; then echo "grain 2 keeps too little of its shape" >&2; exit 1; fi
mkdir -p "$out"; echo '{"n_grains": 2}' > "$out/packing.json"; echo made >> "$out.made"
)SH");
    write(tmp / "b/liggghts_plugin/liggghts_fdem", R"SH(#!/usr/bin/env bash
while [[ $# -gt 0 ]]; do case $1 in -var) eval "v_$2=\$3"; shift 3;; -log) log=$2; shift 2;; *) shift 2;; esac; done
mkdir -p "$v_out"; printf 'step,eps_a\n1,0.1\n' > "$v_out/shear.csv"; pwd > "$v_out/pwd"
printf 'Loop time of 0.5 on 1 procs for 100 steps with 4 atoms\nLoop time of 2.5 on 1 procs for 5000 steps\n' > "$log"
if [[ ${v_dt_safety:-} == 1.0 ]]; then echo "ERROR: fix fdem/dtcrit: dt exceeds the critical step" >> "$log"; exit 1; fi
)SH");
    write(tmp / "b/postproc/fdem_metrics", "#!/usr/bin/env bash\necho 0.5,0.4,0.01,-0.02,0.3,0.2,0.01\n");
  }
  static void write(const std::string& path, const std::string& text) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path) << text;
    std::filesystem::permissions(path, std::filesystem::perms::owner_all);
  }
  SweepCase sweep(const std::string& knob, const std::string& value) {
    return {FDEM_SOURCE_DIR, tmp / "b", tmp / "out", tmp / "csv", knob, value, "0.12", "1", "400", "0.15"};
  }
  std::vector<std::string> rows(const std::string& knob) {
    std::vector<std::string> out;
    std::ifstream in(tmp / ("csv/" + knob + ".csv"));
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
};

// The row without its wall time (a measured number).
std::string without_wall(const std::string& row) {
  std::vector<std::string> f;
  std::istringstream cells(row);
  for (std::string x; std::getline(cells, x, ',');) f.push_back(x);
  f.at(7) = "W";
  std::string out;
  for (const auto& x : f) out += (out.empty() ? "" : ",") + x;
  return out;
}

}  // namespace

TEST_F(SweepFixture, ACaseAppendsItsRowOnceAndSharesItsPacking) {
  run_sweep_case(sweep("dt_safety", "0.2"));
  run_sweep_case(sweep("dt_safety", "1.0"));  // the same packing
  run_sweep_case(sweep("dt_safety", "0.2"));  // has its ROW: skipped
  const auto r = rows("dt_safety");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], "knob,value,d3,seed,n_grains,ranks,steps,wall_s,peak_qp,post_peak_qp,max_contraction,final_eps_v,"
                  "mb_plateau,peak_ac,status");
  EXPECT_EQ(without_wall(r[1]), "dt_safety,0.2,0.12,1,400,1,5000,W,0.5,0.4,0.01,-0.02,0.3,0.2,ok");
  EXPECT_EQ(without_wall(r[2]), "dt_safety,1.0,0.12,1,400,1,5000,W,0.5,0.4,0.01,-0.02,0.3,0.2,"
                                "unstable: dt above critical");
  const double wall = std::stod(r[1].substr(r[1].find(",5000,") + 6));
  EXPECT_GT(wall, 0);
  EXPECT_LE(wall, 2.5);  // the loop time, times the share of CPU the run had
  const std::string pk = tmp / "out/packings/n400_d3_0.12_seed1_dmin0.015";
  std::ifstream made(pk + ".made");
  std::string line;
  int n = 0;
  while (std::getline(made, line)) ++n;
  EXPECT_EQ(n, 1);
  // The solver runs in the source tree (its -in input_scripts/in.biaxial).
  std::ifstream pwd(tmp / "out/dt_safety/0.2/d3_0.12_seed1/run/pwd");
  std::getline(pwd, line);
  EXPECT_EQ(std::filesystem::canonical(line), std::filesystem::canonical(FDEM_SOURCE_DIR));
}

TEST_F(SweepFixture, TheRanksKnobRunsTheSolverUnderMpirunOnThatMany) {
  // A stand-in mpirun (FDEM_MPIRUN) records its words and runs the solver it was given.
  const std::string words = tmp / "mpirun.words";
  write(tmp / "bin/mpirun", "#!/usr/bin/env bash\necho \"$*\" > '" + words +
                                "'\nwhile [[ $# -gt 0 && $1 != */liggghts_fdem ]]; do shift; done\nexec \"$@\"\n");
  ::setenv("FDEM_MPIRUN", (tmp / "bin/mpirun").c_str(), 1);
  run_sweep_case(sweep("ranks", "1"));
  EXPECT_FALSE(std::filesystem::exists(words));  // 1 rank: the solver alone
  run_sweep_case(sweep("ranks", "4"));
  ::unsetenv("FDEM_MPIRUN");
  const auto r = rows("ranks");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(without_wall(r[1]), "ranks,1,0.12,1,8000,1,5000,W,0.5,0.4,0.01,-0.02,0.3,0.2,ok");
  EXPECT_EQ(without_wall(r[2]), "ranks,4,0.12,1,8000,4,5000,W,0.5,0.4,0.01,-0.02,0.3,0.2,ok");
  std::ifstream in(words);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("-np 4 ", 0), 0u) << line;
  if (std::thread::hardware_concurrency() < 4)  // more ranks than cores
    EXPECT_NE(line.find("--oversubscribe"), std::string::npos) << line;
}

TEST_F(SweepFixture, ARefusedPackingIsARowAndACommittedRowIsNotRunAgain) {
  run_sweep_case(sweep("circles", "0.3"));
  const auto r = rows("circles");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[1], "circles,0.3,0.12,1,400,1,0,nan,nan,nan,nan,nan,nan,nan,refused: too few circles");
  // Another machine: the CSV committed, the case folders gone.
  std::filesystem::remove_all(tmp / "out");
  run_sweep_case(sweep("circles", "0.3"));
  EXPECT_EQ(rows("circles").size(), 2u);
  EXPECT_FALSE(std::filesystem::exists(tmp / "out/circles"));
}
