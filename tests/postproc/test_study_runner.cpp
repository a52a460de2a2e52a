// input_scripts/run_study.sh with stand-in generator, solver and mpirun (shell scripts
// written here; FDEM_NO_MPI=1 or FDEM_MPIRUN): case list, skipping finished cases,
// resuming an interrupted case from its newest restart file (of any attempt, or
// consolidated.restart) without losing or duplicating
// rows, the retry on fewer ranks, --case-index, rate cases with --jobs 2, the stage times,
// and the final report.
#include "postproc/study/case_record.h"
#include "postproc/study/csv_columns.h"

#include "temp_dir.h"    // tests/core
#include "test_files.h"  // tests/core

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;
using fdem::test::slurp;

namespace {

// FDEM_TEST_RUNNER: another copy of run_study.sh (next to its in.biaxial), e.g. a broken
// one to see these tests fail.
const std::string kRunner = std::getenv("FDEM_TEST_RUNNER")
                                ? std::getenv("FDEM_TEST_RUNNER")
                                : std::string(FDEM_SOURCE_DIR) + "/input_scripts/run_study.sh";

// Stand-in for `fourier_gen pack`: a packing folder with the files the report reads.
// FAKE_GEN_UNIQUE=1: takes 1 s and makes every packing different (a token in
// packing.json), so that a case shearing another's packing shows whether it was copied.
const char* kFakeGen = R"SH(#!/usr/bin/env bash
set -e
args="$*"
while [[ $# -gt 0 ]]; do case $1 in --out) out=$2; shift 2;; --d3) d3=$2; shift 2;; *) shift;; esac; done
mkdir -p "$out"
echo "$args" > "$out/pack_args"
token=0
if [[ -n ${FAKE_GEN_UNIQUE:-} ]]; then sleep 1; token="$$$(date +%N)"; fi
echo "{\"n_grains\": 2, \"d3\": $d3, \"token\": $token}" > "$out/packing.json"
printf 'id,x,y,theta,r0,area,mass,inertia\n0,0,0,0,1,0.4,1,1\n1,0,0,0,1,0.4,1,1\n' > "$out/grains.csv"
)SH";

// Stand-in for liggghts_fdem with in.biaxial / in.biaxial_resume: the time step line of
// in.fdem_setup in the -log file, consolidation rows and
// consolidated.restart, then one shear row (and shear.<step>.restart every 5 rows, each
// with its seal FILE.sum as fix fdem/restart writes it) per
// 0.02 s; with FAKE_DIE_AT=K it is killed (SIGKILL) at row K, like a lost node (with
// FAKE_DIE_WRITING=1 while writing a restart file: a partial FILE.tmp is left; with
// FAKE_DIE_MID_ROW=1 while writing a row: half a row without newline is left). With
// FAKE_FAIL_AT=K it fails (exit 3, like a body lost between ranks) at row K when run on
// more than one rank (FAKE_NP, set by the stand-in mpirun). -var resume FILE continues
// from it into the new OUT_DIR, whose shear.csv starts at the restart step, as
// in.biaxial_resume does. The -var dt and strain_rate it got go to OUT_DIR/dt_given and
// OUT_DIR/strain_rate_given (the runner gives no dt: a restart file restores the step).
const char* kFakeSolver = R"SH(#!/usr/bin/env bash
set -e
log=/dev/null
while [[ $# -gt 0 ]]; do
  case $1 in -var) eval "v_$2=\$3"; shift 3;; -log) log=$2; shift 2;; *) shift 2;; esac
done
mkdir -p "$v_out"
# The seal fix fdem/restart writes beside a complete restart file (FILE.sum).
seal() { printf '# fdem restart seal\nsize %s\nsha256 %s\nnprocs 1\nprocgrid 1 1 1\n' "$(stat -c %s "$1")" \
  "$(sha256sum < "$1" | cut -d' ' -f1)" > "$1.sum.tmp" && mv "$1.sum.tmp" "$1.sum"; }
{
  echo 'print "fdem: critical time step ${dtcrit} s, time step ${dt_run} s (dt_safety ${dt_safety})"'
  echo "fdem: critical time step 1.5e-05 s, time step 3e-06 s (dt_safety 0.2)"
} > "$log"
if [[ -n ${FAKE_CHECK_ERROR:-} ]]; then  # a message of three lines, as fdem/check_settings writes
  printf '%s\n' 'ERROR: fdem/check_settings:' "  setting kn = '-1' (normal contact stiffness (N/m)): out of range" \
    "  -var target_strian '0.1': the input script has no setting target_strian (x.cpp:40)" 'Total wall time: 0:00:00' >> "$log"
  exit 1
fi
if [[ -n ${v_dt:-} ]]; then echo "$v_dt" > "$v_out/dt_given"; fi
echo "$v_strain_rate" > "$v_out/strain_rate_given"
echo "${v_pressure:-}" > "$v_out/pressure_given"
start=0
if [[ -n ${v_resume:-} ]]; then start=$(cat "$v_resume"); else
  printf 'step,time,lx,eps_v,p\n' > "$v_out/consolidation.csv"
  for s in 0 100 200; do printf '%d,0,0,%g,%d\n' $s 0.0$((s / 100)) $((s * 5000)) >> "$v_out/consolidation.csv"; done
  echo 0 > "$v_out/consolidated.restart"
  seal "$v_out/consolidated.restart"
fi
printf 'step,time,eps_a,eps_v,p,q,q_over_p,inertial_number\n' > "$v_out/shear.csv"
n=$(awk -v t="$v_target_strain" 'BEGIN { print int(t / 0.001 + 0.5) }')
for ((i = start; i <= n; i++)); do
  awk -v i=$i 'BEGIN { e = 0.001 * i; printf "%d,0,%g,%g,1e6,%g,%g,1e-4\n", 1000 + 10 * i, e, 0.1 * e, 4e5 * (1 - exp(-e / 0.002)), 0.4 * (1 - exp(-e / 0.002)) }' >> "$v_out/shear.csv"
  if (( i % 5 == 0 && i > start )); then
    echo $i > "$v_out/tmp"; mv "$v_out/tmp" "$v_out/shear.$((1000 + 10 * i)).restart"
    seal "$v_out/shear.$((1000 + 10 * i)).restart"
  fi
  if [[ -n ${FAKE_DIE_AT:-} && $i -eq $FAKE_DIE_AT ]]; then
    # Killed while writing the next restart file: a partial FILE.tmp stays behind.
    [[ -n ${FAKE_DIE_WRITING:-} ]] && printf 'partial' > "$v_out/shear.$((1000 + 10 * i)).restart.tmp"
    [[ -n ${FAKE_DIE_MID_ROW:-} ]] && printf '%d,0,0.0' $((1010 + 10 * i)) >> "$v_out/shear.csv"
    kill -9 $$
  fi
  if [[ -n ${FAKE_FAIL_AT:-} && ${FAKE_NP:-1} -gt 1 && $i -eq $FAKE_FAIL_AT ]]; then
    echo "ERROR: fix fdem/biaxial: a body was lost" >&2
    exit 3
  fi
  sleep 0.02
done
)SH";

// Stand-in for mpirun: records -np N, and " bind B" for --bind-to B (one line per call in
// FAKE_MPIRUN_LOG), and runs the command with FAKE_NP=N.
const char* kFakeMpirun = R"SH(#!/usr/bin/env bash
np= bind=
while [[ $# -gt 0 ]]; do
  case $1 in
    -np) np=$2; shift 2;; --bind-to) bind=" bind $2"; shift 2;;
    --allow-run-as-root|--oversubscribe) shift;; *) break;;
  esac
done
echo "$np$bind" >> "$FAKE_MPIRUN_LOG"
FAKE_NP=$np exec "$@"
)SH";

void write_exe(const fs::path& p, const char* text) {
  std::ofstream(p) << text;
  fs::permissions(p, fs::perms::owner_all);
}

struct RunnerFixture : ::testing::Test {
  fdem::test::TempDir tmp{"runner"};
  fs::path root = tmp.path;
  void SetUp() override {
    write_exe(root / "fake_gen", kFakeGen);
    write_exe(root / "fake_solver", kFakeSolver);
    write_exe(root / "fake_mpirun", kFakeMpirun);
  }
  // The runner's command line; `prefix` goes before it (environment settings). Two grains
  // a packing, unless a case list (--cases) sets them.
  std::string command(const std::string& args, const std::string& prefix = "") const {
    const std::string grains = args.find("--cases") == std::string::npos ? "--n 2" : "";
    return fmt::format(
        "FDEM_NO_MPI=1 FDEM_FOURIER_GEN='{0}/fake_gen' FDEM_LIGGGHTS='{0}/fake_solver' "
        "FDEM_STUDY_REPORT='{1}' FDEM_GROUP_REPORT='{7}' FDEM_CASE='{5}' {2} bash '{3}' --study '{0}/study' "
        "--docs '{0}/docs' --results '{0}/results' {6} --poll 0.2 {4} >> '{0}/runner.log' 2>&1",
        root.string(), FDEM_STUDY_REPORT_EXE, prefix, kRunner, args, FDEM_CASE_EXE, grains,
        FDEM_GROUP_REPORT_EXE);
  }
  // Runs the runner (command()). Returns the exit status.
  int run(const std::string& args, const std::string& prefix = "") {
    const int rc = std::system(command(args, prefix).c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
};

}  // namespace

TEST_F(RunnerFixture, ListsTheDefaultStudyWithScatterAndRateCases) {
  ASSERT_EQ(run("--list"), 0);
  const std::string log = slurp(root / "runner.log");
  for (const char* name : {"0 d3_0.00", "4 d3_0.18", "5 d3_0.12_seed2", "6 d3_0.12_slow4"})
    EXPECT_NE(log.find(name), std::string::npos) << name << "\n" << log;
}

TEST_F(RunnerFixture, RunsCasesSkipsFinishedOnesAndReports) {
  const std::string args =
      "--d3 '0 0.12' --target-strain 0.01 --no-rate --scatter-d3 0.12 --jobs 2";
  ASSERT_EQ(run(args), 0) << slurp(root / "runner.log");
  for (const char* c : {"d3_0.00", "d3_0.12", "d3_0.12_seed2"}) {
    EXPECT_TRUE(fs::exists(root / "study" / c / "DONE")) << c;
    const std::string json = slurp(root / "study" / c / "case.json");
    EXPECT_NE(json.find("\"status\": \"done\""), std::string::npos) << json;
  }
  EXPECT_NE(slurp(root / "study" / "d3_0.12_seed2" / "case.json").find("\"role\": \"scatter\""),
            std::string::npos);
  const std::string md = slurp(root / "docs" / "study.md");
  EXPECT_NE(md.find("d3_0.12_seed2"), std::string::npos);
  EXPECT_NE(md.find("1. **"), std::string::npos);
  // A second run touches nothing finished.
  const auto t = fs::last_write_time(root / "study" / "d3_0.00" / "run" / "shear.csv");
  ASSERT_EQ(run(args + " --no-report"), 0);
  EXPECT_EQ(fs::last_write_time(root / "study" / "d3_0.00" / "run" / "shear.csv"), t);
  EXPECT_NE(slurp(root / "runner.log").find("[d3_0.00] finished earlier: skipped"),
            std::string::npos);
}

TEST_F(RunnerFixture, InterruptedCaseResumesFromItsRestartWithoutLosingRows) {
  // --retry-ranks 0: this test is about resuming in a later invocation, not the retry.
  const std::string args = "--case d3_0.06 --d3 0.06 --target-strain 0.05 --retry-ranks 0";
  // The solver dies at row 23 of 51: the newest restart is the one of row 20.
  EXPECT_NE(run(args, "FAKE_DIE_AT=23"), 0);
  const fs::path c = root / "study" / "d3_0.06";
  ASSERT_FALSE(fs::exists(c / "DONE"));
  ASSERT_TRUE(fs::exists(c / "run" / "shear.1200.restart")) << slurp(root / "runner.log");
  ASSERT_EQ(run(args), 0) << slurp(root / "runner.log");
  EXPECT_TRUE(fs::exists(c / "DONE"));
  EXPECT_NE(slurp(root / "runner.log").find("resuming from"), std::string::npos)
      << slurp(root / "runner.log");
  const auto shear = fdem::study::read_csv_columns((c / "run" / "shear.csv").string());
  const auto& step = shear.col("step");
  ASSERT_EQ(step.size(), 51u);  // every strain increment exactly once
  for (std::size_t i = 0; i < step.size(); ++i) EXPECT_EQ(step[i], 1000 + 10.0 * i) << i;
  EXPECT_EQ(fdem::study::read_csv_columns((c / "run" / "consolidation.csv").string()).rows(),
            3u);
  const std::string json = slurp(c / "case.json");
  EXPECT_NE(json.find("\"attempts\": 2"), std::string::npos) << json;
  EXPECT_NE(json.find("\"steps\": 500"), std::string::npos) << json;  // shear steps
  EXPECT_TRUE(fs::exists(c / "run" / "shear.attempt1.csv"));  // first attempt kept
  EXPECT_TRUE(fs::exists(c / "resume2" / "shear.csv"));
}

TEST_F(RunnerFixture, RestartFileKilledWhileWritingIsRemovedAndNotResumedFrom) {
  const std::string args = "--case d3_0.06 --d3 0.06 --target-strain 0.05 --retry-ranks 0";
  EXPECT_NE(run(args, "FAKE_DIE_AT=23 FAKE_DIE_WRITING=1"), 0);
  const fs::path c = root / "study" / "d3_0.06";
  ASSERT_TRUE(fs::exists(c / "run" / "shear.1230.restart.tmp")) << slurp(root / "runner.log");
  ASSERT_EQ(run(args), 0) << slurp(root / "runner.log");
  const std::string log = slurp(root / "runner.log");
  EXPECT_NE(log.find("removing the incomplete restart file"), std::string::npos) << log;
  EXPECT_NE(log.find("resuming from " + (c / "run" / "shear.1200.restart").string()),
            std::string::npos) << log;
  EXPECT_FALSE(fs::exists(c / "run" / "shear.1230.restart.tmp"));
  const auto shear = fdem::study::read_csv_columns((c / "run" / "shear.csv").string());
  ASSERT_EQ(shear.col("step").size(), 51u);
}

// A restart file that is not the one its run completed (its seal FILE.sum records another
// size or SHA-256) is never resumed from: the runner sets it aside as FILE.rejected, says
// so on the terminal and in attempts.log, and resumes from the previous file; the curve
// is whole. (Resuming from it hung or mixed in damaged data.)
TEST_F(RunnerFixture, ADamagedNewestRestartIsSetAsideAndThePreviousOneResumed) {
  const std::string args = "--case d3_0.06 --d3 0.06 --target-strain 0.05 --retry-ranks 0";
  EXPECT_NE(run(args, "FAKE_DIE_AT=23"), 0);
  const fs::path c = root / "study" / "d3_0.06";
  const fs::path newest = c / "run" / "shear.1200.restart", previous = c / "run" / "shear.1150.restart";
  ASSERT_TRUE(fs::exists(newest.string() + ".sum")) << slurp(root / "runner.log");
  // Same size, other bytes.
  std::string bytes = slurp(newest);
  ASSERT_FALSE(bytes.empty());
  bytes[0] = bytes[0] == '9' ? '8' : '9';
  std::ofstream(newest, std::ios::binary | std::ios::trunc) << bytes;
  ASSERT_EQ(run(args), 0) << slurp(root / "runner.log");
  const std::string log = slurp(root / "runner.log");
  EXPECT_NE(log.find(newest.string() + " fails its integrity check (its SHA-256 is not the one its seal records"),
            std::string::npos) << log;
  EXPECT_NE(log.find("falling back to the previous restart file"), std::string::npos) << log;
  EXPECT_NE(log.find("resuming from " + previous.string()), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(newest.string() + ".rejected"));
  EXPECT_FALSE(fs::exists(newest));
  const std::string attempts = slurp(c / "attempts.log");
  EXPECT_NE(attempts.find("rejected " + newest.string() + ": its SHA-256"), std::string::npos) << attempts;
  const auto shear = fdem::study::read_csv_columns((c / "run" / "shear.csv").string());
  ASSERT_EQ(shear.col("step").size(), 51u);
}

// A restart without its seal (killed between the file and its seal, or written before
// seals) is not resumed from either; with none left the case starts again.
TEST_F(RunnerFixture, AnUnsealedRestartIsNotResumedFrom) {
  const std::string args = "--case d3_0.06 --d3 0.06 --target-strain 0.05 --retry-ranks 0";
  EXPECT_NE(run(args, "FAKE_DIE_AT=7"), 0);
  const fs::path c = root / "study" / "d3_0.06";
  ASSERT_TRUE(fs::exists(c / "run" / "shear.1050.restart")) << slurp(root / "runner.log");
  fs::remove(c / "run" / "shear.1050.restart.sum");
  fs::remove(c / "run" / "consolidated.restart.sum");
  ASSERT_EQ(run(args), 0) << slurp(root / "runner.log");
  const std::string log = slurp(root / "runner.log");
  EXPECT_NE(log.find("shear.1050.restart fails its integrity check (it has no seal"), std::string::npos) << log;
  EXPECT_NE(log.find("consolidated.restart fails its integrity check (it has no seal"), std::string::npos) << log;
  EXPECT_NE(log.find("no restart file yet: starting again"), std::string::npos) << log;
  const auto shear = fdem::study::read_csv_columns((c / "run" / "shear.csv").string());
  EXPECT_EQ(shear.col("step").size(), 51u);
}

namespace {

// Every strain increment of a 0.05 run exactly once: steps 1000, 1010, ..., 1500.
void expect_whole_curve(const fs::path& shear_csv) {
  const auto shear = fdem::study::read_csv_columns(shear_csv.string());
  const auto& step = shear.col("step");
  ASSERT_EQ(step.size(), 51u) << shear_csv;
  for (std::size_t i = 0; i < step.size(); ++i) EXPECT_EQ(step[i], 1000 + 10.0 * i) << i;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

TEST_F(RunnerFixture, InterruptedTwiceResumesFromTheNewestRestartOfAnyAttempt) {
  const std::string args = "--case d3_0.06 --d3 0.06 --target-strain 0.05 --retry-ranks 0";
  const fs::path c = root / "study" / "d3_0.06";
  // Killed at row 23 (restarts up to row 20 in run/), then, resumed from row 20, killed at
  // row 37 in the middle of writing a row (restarts of rows 25, 30, 35 in resume2/).
  EXPECT_NE(run(args, "FAKE_DIE_AT=23"), 0);
  EXPECT_NE(run(args, "FAKE_DIE_AT=37 FAKE_DIE_MID_ROW=1"), 0);
  ASSERT_TRUE(fs::exists(c / "resume2" / "shear.1350.restart")) << slurp(root / "runner.log");
  ASSERT_FALSE(fs::exists(c / "DONE"));
  ASSERT_EQ(run(args), 0) << slurp(root / "runner.log");
  const std::string log = slurp(root / "runner.log");
  // The third attempt continues from the newest restart, the second attempt's.
  EXPECT_NE(log.find(fmt::format("resuming from {} into {}", (c / "resume2" / "shear.1350.restart").string(),
                                 (c / "resume3").string())),
            std::string::npos)
      << log;
  expect_whole_curve(c / "run" / "shear.csv");
  EXPECT_EQ(fdem::study::read_csv_columns((c / "run" / "shear.attempt1.csv").string()).rows(), 24u);
  const std::string json = slurp(c / "case.json");
  EXPECT_NE(json.find("\"attempts\": 3"), std::string::npos) << json;
  EXPECT_NE(json.find("\"shear\": {\"wall_s\": "), std::string::npos) << json;
  EXPECT_NE(json.find(", \"steps\": 500}"), std::string::npos) << json;
}

TEST_F(RunnerFixture, ResumesFromConsolidatedRestart) {
  const std::string args = "--case d3_0.06 --d3 0.06 --target-strain 0.05 --retry-ranks 0";
  const fs::path c = root / "study" / "d3_0.06";
  // Killed at shear row 2: only the end-of-consolidation restart exists.
  EXPECT_NE(run(args, "FAKE_DIE_AT=2"), 0);
  ASSERT_TRUE(fs::exists(c / "run" / "consolidated.restart"));
  ASSERT_FALSE(fs::exists(c / "run" / "shear.1050.restart"));
  ASSERT_EQ(run(args), 0) << slurp(root / "runner.log");
  const std::string log = slurp(root / "runner.log");
  EXPECT_NE(log.find("resuming from " + (c / "run" / "consolidated.restart").string()), std::string::npos)
      << log;
  // The restart file's record restores the time step: no -var dt overrides it.
  EXPECT_FALSE(fs::exists(c / "resume2" / "dt_given"));
  expect_whole_curve(c / "run" / "shear.csv");
  EXPECT_NE(slurp(c / "case.json").find("\"attempts\": 2"), std::string::npos);
}

TEST_F(RunnerFixture, AFailedCaseIsRetriedOnFewerRanksFromItsNewestRestart) {
  const std::string args = "--case d3_0.06 --d3 0.06 --target-strain 0.05 --ranks 2";
  const std::string mpi = fmt::format("FDEM_NO_MPI=0 FDEM_MPIRUN='{0}/fake_mpirun' FAKE_MPIRUN_LOG='{0}/np.log' "
                                      "FAKE_FAIL_AT=23",
                                      root.string());
  const fs::path c = root / "study" / "d3_0.06";
  ASSERT_EQ(run(args, mpi), 0) << slurp(root / "runner.log");
  const std::string log = slurp(root / "runner.log");
  EXPECT_NE(log.find("[d3_0.06] solver failed (exit 3)"), std::string::npos) << log;
  EXPECT_NE(log.find("[d3_0.06] retrying from its newest restart on 1 rank(s)"), std::string::npos) << log;
  EXPECT_NE(log.find("resuming from " + (c / "run" / "shear.1200.restart").string()), std::string::npos) << log;
  EXPECT_EQ(slurp(root / "np.log"), "2 bind none\n1 bind none\n");  // mpirun -np 2, then -np 1
  EXPECT_TRUE(fs::exists(c / "DONE"));
  expect_whole_curve(c / "run" / "shear.csv");
  const std::string json = slurp(c / "case.json");
  EXPECT_NE(json.find("\"ranks\": 1,"), std::string::npos) << json;  // the run that finished it
  EXPECT_NE(json.find("\"attempts\": 2"), std::string::npos) << json;
}

// Cases run at once, by one runner or by two, must not be bound to the same core, which
// OpenMPI's default (rank 0 of each mpirun on core 0) does.
TEST_F(RunnerFixture, CasesAreNeverBoundToOneCore) {
  const std::string mpi = fmt::format("FDEM_NO_MPI=0 FDEM_MPIRUN='{0}/fake_mpirun' FAKE_MPIRUN_LOG='{0}/np.log'",
                                      root.string());
  ASSERT_EQ(run("--d3 '0 0.06' --no-scatter --no-rate --target-strain 0.01 --ranks 1 --jobs 2 --no-report", mpi), 0)
      << slurp(root / "runner.log");
  EXPECT_EQ(slurp(root / "np.log"), "1 bind none\n1 bind none\n");
  // One case of a runner, as an array task runs it beside others (another D3: the
  // finished cases are restored from the results folder, not run again).
  fs::remove(root / "np.log");
  ASSERT_EQ(run("--d3 '0.12 0.18' --no-scatter --no-rate --target-strain 0.01 --ranks 1 --case d3_0.12", mpi), 0)
      << slurp(root / "runner.log");
  EXPECT_EQ(slurp(root / "np.log"), "1 bind none\n") << slurp(root / "runner.log");
}

TEST_F(RunnerFixture, WithoutRetryRanksAFailedCaseStaysFailed) {
  const std::string mpi = fmt::format("FDEM_NO_MPI=0 FDEM_MPIRUN='{0}/fake_mpirun' FAKE_MPIRUN_LOG='{0}/np.log' "
                                      "FAKE_FAIL_AT=23",
                                      root.string());
  EXPECT_EQ(run("--case d3_0.06 --d3 0.06 --target-strain 0.05 --ranks 2 --retry-ranks 0", mpi), 1);
  EXPECT_EQ(slurp(root / "np.log"), "2 bind none\n");
  EXPECT_FALSE(fs::exists(root / "study" / "d3_0.06" / "DONE"));
  EXPECT_FALSE(fs::exists(root / "study" / "d3_0.06" / "resume2"));
  EXPECT_EQ(slurp(root / "runner.log").find("retrying"), std::string::npos);
}

TEST_F(RunnerFixture, CaseIndexRunsOnlyThatCaseOfTheList) {
  const std::string args = "--d3 '0 0.06 0.12' --target-strain 0.01";
  ASSERT_EQ(run("--case-index 1 " + args), 0) << slurp(root / "runner.log");
  EXPECT_TRUE(fs::exists(root / "study" / "d3_0.06" / "DONE"));
  for (const char* other : {"d3_0.00", "d3_0.12", "d3_0.12_seed2", "d3_0.12_slow4"})
    EXPECT_FALSE(fs::exists(root / "study" / other)) << other;
  EXPECT_FALSE(fs::exists(root / "docs" / "study.md"));  // one array task: no report
  // Index 3 of this list is the second-seed case.
  ASSERT_EQ(run("--case-index 3 " + args), 0) << slurp(root / "runner.log");
  EXPECT_NE(slurp(root / "study" / "d3_0.12_seed2" / "case.json")
                .find("\"seed\": 2, \"role\": \"scatter\", \"reference\": \"d3_0.12\""),
            std::string::npos);
  EXPECT_FALSE(fs::exists(root / "study" / "d3_0.12"));
  // Past the end of the list.
  EXPECT_EQ(run("--case-index 5 " + args), 2);
  EXPECT_NE(slurp(root / "runner.log").find("no case '#5' (see --list)"), std::string::npos);
}

TEST_F(RunnerFixture, RateCaseWithTwoJobsShearsItsReferencesConsolidatedSample) {
  // Both cases start at once; the reference takes 1 s to pack.
  const std::string args = "--d3 0.12 --no-scatter --target-strain 0.01 --strain-rate 2 --jobs 2 --no-report";
  ASSERT_EQ(run(args, "FAKE_GEN_UNIQUE=1"), 0) << slurp(root / "runner.log");
  const fs::path ref = root / "study" / "d3_0.12", slow = root / "study" / "d3_0.12_slow4";
  ASSERT_TRUE(fs::exists(ref / "DONE"));
  ASSERT_TRUE(fs::exists(slow / "DONE"));
  EXPECT_EQ(slurp(slow / "packing" / "packing.json"), slurp(ref / "packing" / "packing.json"));
  EXPECT_EQ(slurp(root / "runner.log").find("[d3_0.12_slow4] pack:"), std::string::npos)
      << slurp(root / "runner.log");
  EXPECT_EQ(trimmed(slurp(ref / "run" / "strain_rate_given")), "2");
  EXPECT_EQ(trimmed(slurp(slow / "run" / "strain_rate_given")), "0.5");
  const std::string json = slurp(slow / "case.json");
  EXPECT_NE(json.find("\"seed\": 1, \"role\": \"rate\", \"reference\": \"d3_0.12\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"strain_rate\": 0.5, \"rate_factor\": 0.25,"), std::string::npos) << json;
  // It sheared the reference's consolidated state (whose record restores the time step:
  // no -var dt) and took the reference's consolidation curve, not its work: 0
  // consolidation steps.
  EXPECT_NE(slurp(root / "runner.log").find("[d3_0.12_slow4] shearing the consolidated state of "
                                            "d3_0.12"),
            std::string::npos) << slurp(root / "runner.log");
  EXPECT_FALSE(fs::exists(slow / "run" / "dt_given"));
  EXPECT_EQ(slurp(slow / "run" / "consolidation.csv"), slurp(ref / "run" / "consolidation.csv"));
  const auto cons = json.find("\"consolidate\": {\"wall_s\": ");
  ASSERT_NE(cons, std::string::npos) << json;
  EXPECT_EQ(json.substr(json.find(", ", cons), 13), ", \"steps\": 0}") << json;
}

TEST_F(RunnerFixture, RateCaseWhoseReferenceHasNoConsolidatedStateConsolidatesItsPacking) {
  ASSERT_EQ(run("--d3 0.12 --no-scatter --no-rate --target-strain 0.01 --no-report"), 0);
  // The reference as a restored case has it: curves, no restart files.
  fs::remove(root / "study" / "d3_0.12" / "run" / "consolidated.restart");
  ASSERT_EQ(run("--d3 0.12 --no-scatter --target-strain 0.01 --no-report"), 0)
      << slurp(root / "runner.log");
  const fs::path slow = root / "study" / "d3_0.12_slow4";
  ASSERT_TRUE(fs::exists(slow / "DONE")) << slurp(root / "runner.log");
  EXPECT_EQ(slurp(root / "runner.log").find("shearing the consolidated state"), std::string::npos);
  EXPECT_TRUE(fs::exists(slow / "run" / "consolidated.restart"));
}

namespace {

// Running processes whose command line holds every one of `words`.
int processes_with(const std::vector<std::string>& words) {
  int n = 0;
  std::error_code ec;
  for (fs::directory_iterator it("/proc", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string pid = it->path().filename().string();
    if (pid.empty() || !std::isdigit(static_cast<unsigned char>(pid[0]))) continue;
    std::string cmd = slurp(it->path() / "cmdline");
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    bool all = !cmd.empty();
    for (const auto& w : words) all = all && cmd.find(w) != std::string::npos;
    n += all;
  }
  return n;
}

}  // namespace

TEST_F(RunnerFixture, StageTimesCoverTheRunAndStopChangingWithIt) {
  // 101 rows of 0.02 s: the solver runs at least 2 s; a progress line every second.
  ASSERT_EQ(run("--case d3_0.06 --d3 0.06 --target-strain 0.1 --poll 1"), 0) << slurp(root / "runner.log");
  const fs::path c = root / "study" / "d3_0.06";
  // The monitor ends with its case: nothing keeps adding time once the runner returned.
  EXPECT_EQ(processes_with({"fdem_case", "monitor", c.string()}), 0);
  const std::string timing = slurp(c / "timing.env");
  usleep(1500 * 1000);  // longer than a poll
  EXPECT_EQ(slurp(c / "timing.env"), timing);
  const auto rec = fdem::study::read_case_json((c / "case.json").string());
  const auto t = fdem::study::read_timing(c.string());
  EXPECT_EQ(rec.timing.shear_s.text(), t.shear_s.text());
  EXPECT_EQ(rec.timing.consolidate_s.text(), t.consolidate_s.text());
  EXPECT_EQ(rec.status, "done");
  EXPECT_FALSE(t.solver_start.has_value());
  // The stage times add up to the solver's run, almost all of it shear.
  const double solver_s = rec.timing.shear_s.value() + rec.timing.consolidate_s.value();
  EXPECT_GE(solver_s, 2.0) << timing;
  EXPECT_LT(solver_s, 30.0) << timing;
  EXPECT_GE(rec.timing.shear_s.value(), 1.9) << timing;
  EXPECT_EQ(rec.timing.consolidate_steps, 200);
  EXPECT_EQ(rec.timing.shear_steps, 1000);
  EXPECT_NE(slurp(root / "runner.log").find("[d3_0.06] shear       step"), std::string::npos);  // progress
}

// Ctrl-C or a kill of the runner stops the case's solver and progress monitor too, and
// the runner exits 130: nothing of the case goes on running (or writing) after it.
TEST_F(RunnerFixture, AStoppedRunnerStopsItsSolverAndMonitor) {
  // 1001 rows of 0.02 s: the solver would run 20 s.
  const std::string cmd = command("--case d3_0.06 --d3 0.06 --target-strain 1");
  const std::string r = root.string();
  ASSERT_EQ(std::system(fmt::format("({} & echo $! > '{}/pid'; wait $!; echo $? > '{}/rc') &", cmd, r, r).c_str()), 0);
  const fs::path c = root / "study" / "d3_0.06";
  for (int i = 0; i < 300 && !fs::exists(c / "run" / "shear.csv"); ++i) usleep(100 * 1000);
  ASSERT_TRUE(fs::exists(c / "run" / "shear.csv")) << slurp(root / "runner.log");
  EXPECT_GE(processes_with({"fake_solver", c.string()}), 1);
  ASSERT_EQ(std::system(fmt::format("kill -TERM $(cat '{}/pid')", r).c_str()), 0);
  for (int i = 0; i < 100 && !fs::exists(root / "rc"); ++i) usleep(100 * 1000);
  ASSERT_TRUE(fs::exists(root / "rc")) << slurp(root / "runner.log");
  EXPECT_EQ(trimmed(slurp(root / "rc")), "130") << slurp(root / "runner.log");
  EXPECT_EQ(processes_with({"fake_solver", c.string()}), 0);
  EXPECT_EQ(processes_with({"fdem_case", "monitor", c.string()}), 0);
  EXPECT_FALSE(fs::exists(c / "DONE"));
}

// --- Ensembles (--seeds N) ------------------------------------------------------------

namespace {

// The "K NAME" lines of a --list run.
std::vector<std::string> list_lines(const std::string& log) {
  std::vector<std::string> out;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

}  // namespace

TEST_F(RunnerFixture, ListsAnEnsembleSeedMajorThenTheRateEnsemble) {
  ASSERT_EQ(run("--list --seeds 4"), 0) << slurp(root / "runner.log");
  std::vector<std::string> expected;
  int k = 0;
  for (int s = 1; s <= 4; ++s)
    for (const char* d3 : {"0.00", "0.02", "0.06", "0.12", "0.18"})
      expected.push_back(fmt::format("{} d3_{}_s{}", k++, d3, s));
  for (int s = 1; s <= 4; ++s) expected.push_back(fmt::format("{} d3_0.12_slow4_s{}", k++, s));
  EXPECT_EQ(list_lines(slurp(root / "runner.log")), expected);
}

TEST_F(RunnerFixture, WithoutSeedsTheListIsTheSingleSeedStudy) {
  ASSERT_EQ(run("--list"), 0);
  const std::vector<std::string> expected = {"0 d3_0.00", "1 d3_0.02", "2 d3_0.06",
                                             "3 d3_0.12", "4 d3_0.18", "5 d3_0.12_seed2",
                                             "6 d3_0.12_slow4"};
  EXPECT_EQ(list_lines(slurp(root / "runner.log")), expected);
}

TEST_F(RunnerFixture, SeedsOptionsShapeTheList) {
  ASSERT_EQ(run("--list --seeds 2 --seed 3 --d3 '0 0.12' --rate-d3 0"), 0);
  const std::vector<std::string> expected = {"0 d3_0.00_s3", "1 d3_0.12_s3", "2 d3_0.00_s4",
                                             "3 d3_0.12_s4", "4 d3_0.00_slow4_s3",
                                             "5 d3_0.00_slow4_s4"};
  EXPECT_EQ(list_lines(slurp(root / "runner.log")), expected);
  fs::remove(root / "runner.log");
  ASSERT_EQ(run("--list --seeds 1 --d3 0.06 --no-rate"), 0);
  EXPECT_EQ(list_lines(slurp(root / "runner.log")), std::vector<std::string>{"0 d3_0.06_s1"});
}

TEST_F(RunnerFixture, BadSeedCountIsRefused) {
  for (const char* bad : {"0", "-2", "two"}) {
    fs::remove(root / "runner.log");
    EXPECT_EQ(run(fmt::format("--list --seeds {}", bad)), 2) << bad;
    EXPECT_NE(slurp(root / "runner.log").find("--seeds must be a positive integer"),
              std::string::npos)
        << slurp(root / "runner.log");
  }
}

TEST_F(RunnerFixture, RunsAnEnsembleWithItsRateCasesAndReportsIt) {
  const std::string args = "--seeds 2 --d3 '0 0.12' --target-strain 0.01 --jobs 2";
  ASSERT_EQ(run(args), 0) << slurp(root / "runner.log");
  for (const char* c : {"d3_0.00_s1", "d3_0.12_s1", "d3_0.00_s2", "d3_0.12_s2",
                        "d3_0.12_slow4_s1", "d3_0.12_slow4_s2"})
    EXPECT_TRUE(fs::exists(root / "study" / c / "DONE")) << c;
  const std::string json = slurp(root / "study" / "d3_0.12_slow4_s2" / "case.json");
  EXPECT_NE(json.find("\"seed\": 2, \"role\": \"rate\", \"reference\": \"d3_0.12_s2\""),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"rate_factor\": 0.25"), std::string::npos) << json;
  EXPECT_FALSE(fs::exists(root / "study" / "d3_0.12_seed2"));  // no separate scatter case
  const std::string md = slurp(root / "docs" / "study.md");
  EXPECT_NE(md.find("Ensemble: seeds 1, 2"), std::string::npos) << md;
  EXPECT_NE(md.find("| D3=0 | D3=0.12 | D3=0.12 rate/4 |"), std::string::npos) << md;
  // One case of the ensemble by index, as an array task: the last one is slow4_s2.
  fs::remove_all(root / "study" / "d3_0.12_slow4_s2");
  ASSERT_EQ(run("--case-index 5 " + args), 0) << slurp(root / "runner.log");
  EXPECT_TRUE(fs::exists(root / "study" / "d3_0.12_slow4_s2" / "DONE"));
}

// The single-seed list's names (d3_<D3>, d3_<D3>_seed2, d3_<D3>_slow4) are its own: an
// ensemble in the same folder runs its cases under theirs.
TEST_F(RunnerFixture, AnEnsembleRunsItsCasesUnderItsOwnNames) {
  ASSERT_EQ(run("--d3 0.12 --target-strain 0.01 --no-report"), 0) << slurp(root / "runner.log");
  ASSERT_TRUE(fs::exists(root / "study" / "d3_0.12" / "DONE"));
  ASSERT_EQ(run("--seeds 2 --d3 0.12 --target-strain 0.01 --no-report"), 0) << slurp(root / "runner.log");
  for (const char* c : {"d3_0.12_s1", "d3_0.12_s2", "d3_0.12_slow4_s1", "d3_0.12_slow4_s2"})
    EXPECT_TRUE(fs::exists(root / "study" / c / "liggghts.log.attempt1")) << c;
  EXPECT_EQ(slurp(root / "runner.log").find("finished earlier as"), std::string::npos);
}

TEST_F(RunnerFixture, CommittedCasesAreRestoredOnAFreshMachineNotRunAgain) {
  const std::string args = "--seeds 2 --d3 '0 0.12' --target-strain 0.01 --no-report";
  ASSERT_EQ(run(args), 0) << slurp(root / "runner.log");
  const fs::path published = root / "results" / "d3_0.12_s2";
  for (const char* f : {"case.json", "shear.csv", "consolidation.csv", "packing.json", "DONE",
                        "attempts.log"})
    EXPECT_TRUE(fs::exists(published / f)) << f;
  // Another machine: the checkout's results, no study folder.
  fs::rename(root / "study", root / "study.first");
  fs::remove(root / "runner.log");
  ASSERT_EQ(run("--report-only " + args), 0) << slurp(root / "runner.log");
  const std::string log = slurp(root / "runner.log");
  for (const char* c : {"d3_0.00_s1", "d3_0.12_s1", "d3_0.00_s2", "d3_0.12_s2",
                        "d3_0.12_slow4_s1", "d3_0.12_slow4_s2"}) {
    EXPECT_NE(log.find(fmt::format("[{}] restoring the finished case", c)), std::string::npos)
        << log;
    const fs::path dir = root / "study" / c;
    EXPECT_TRUE(fs::exists(dir / "DONE")) << c;
    EXPECT_TRUE(fs::exists(dir / "packing" / "grains.csv")) << c;  // regenerated
    EXPECT_FALSE(fs::exists(dir / "liggghts.log.attempt1")) << c;  // not run again
    EXPECT_EQ(slurp(dir / "run" / "shear.csv"),
              slurp(root / "study.first" / c / "run" / "shear.csv")) << c;
    EXPECT_EQ(slurp(dir / "case.json"), slurp(root / "study.first" / c / "case.json")) << c;
  }
  // The report of the restored folder is the report of the original one.
  const std::string md = slurp(root / "docs" / "study.md");
  EXPECT_NE(md.find("| D3=0 | D3=0.12 | D3=0.12 rate/4 |"), std::string::npos) << md;
  // The per-case numbers go with the cases (--results), the report to --docs.
  EXPECT_TRUE(fs::exists(root / "results" / "study_summary.csv"));
  EXPECT_FALSE(fs::exists(root / "docs" / "study_summary.csv"));
  EXPECT_FALSE(fs::exists(root / "docs" / "study_data"));
  // Nothing is left to run: the next run skips every case.
  ASSERT_EQ(run(args), 0);
  EXPECT_EQ(slurp(root / "runner.log").find("biaxial: strain rate"), std::string::npos);
  // --restore-only restores into another folder and neither runs nor reports.
  fs::remove(root / "docs" / "study.md");
  ASSERT_EQ(run("--restore-only " + args + " --study '" + (root / "other").string() + "'"), 0);
  EXPECT_TRUE(fs::exists(root / "other" / "d3_0.12_slow4_s2" / "DONE"));
  EXPECT_FALSE(fs::exists(root / "docs" / "study.md"));
}

TEST_F(RunnerFixture, ACommittedCaseWhosePackingIsNotReproducedIsNotRestored) {
  const std::string args = "--seeds 1 --d3 0.12 --target-strain 0.01 --no-rate --no-report";
  ASSERT_EQ(run(args), 0) << slurp(root / "runner.log");
  fs::remove_all(root / "study");
  // The committed packing.json says token 5; the generator now makes token 0.
  const fs::path committed = root / "results" / "d3_0.12_s1" / "packing.json";
  std::string text = slurp(committed);
  text.replace(text.find("\"token\": 0"), 10, "\"token\": 5");
  std::ofstream(committed) << text;
  fs::remove(root / "runner.log");
  EXPECT_NE(run(args), 0);
  const std::string log = slurp(root / "runner.log");
  EXPECT_NE(log.find("differ at token: committed 5, regenerated 0"), std::string::npos) << log;
  EXPECT_NE(log.find("[d3_0.12_s1] not restored"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(root / "study" / "d3_0.12_s1"));
  EXPECT_FALSE(fs::exists(root / "study" / ".d3_0.12_s1.restoring"));
  EXPECT_EQ(slurp(committed), text);  // the committed case is left as it was
}

TEST_F(RunnerFixture, ACommittedCaseOfOtherParametersIsLeftAloneAndTheCaseRuns) {
  ASSERT_EQ(run("--seeds 1 --d3 0.12 --target-strain 0.02 --no-rate --no-report"), 0);
  fs::remove_all(root / "study");
  fs::remove(root / "runner.log");
  ASSERT_EQ(run("--seeds 1 --d3 0.12 --target-strain 0.01 --no-rate --no-report"), 0);
  const std::string log = slurp(root / "runner.log");
  EXPECT_EQ(log.find("restoring"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(root / "study" / "d3_0.12_s1" / "liggghts.log.attempt1")) << log;
}

TEST_F(RunnerFixture, ACommittedCaseOfAnotherTimeStepFactorIsNotRestored) {
  ASSERT_EQ(run("--seeds 1 --d3 0.12 --target-strain 0.01 --no-rate --no-report"), 0);
  const std::string committed = slurp(root / "results" / "d3_0.12_s1" / "case.json");
  EXPECT_NE(committed.find("\"dt_safety\": 0.3, "), std::string::npos) << committed;  // in.fdem_defaults'
  fs::remove_all(root / "study");
  fs::remove(root / "runner.log");
  ASSERT_EQ(run("--seeds 1 --d3 0.12 --target-strain 0.01 --no-rate --no-report --var dt_safety 0.35"), 0);
  const std::string log = slurp(root / "runner.log");
  EXPECT_EQ(log.find("restoring"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(root / "study" / "d3_0.12_s1" / "liggghts.log.attempt1")) << log;
  const std::string rerun = slurp(root / "study" / "d3_0.12_s1" / "case.json");
  EXPECT_NE(rerun.find("\"dt_safety\": 0.35, "), std::string::npos) << rerun;
}

// Options: each refused naming the option and its value, before anything runs.
TEST_F(RunnerFixture, BadOptionValuesAreRefusedNamingOptionAndValue) {
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--jobs 0", "--jobs must be an integer >= 1, not '0'"},
           {"--jobs two", "--jobs must be an integer >= 1, not 'two'"},
           {"--poll 0", "--poll must be a positive number, not '0'"},
           {"--poll -1", "--poll must be a positive number, not '-1'"},
           {"--ranks 0", "--ranks must be an integer >= 1, not '0'"},
           {"--retry-ranks -1", "--retry-ranks must be an integer >= 0, not '-1'"},
           {"--n 1.5", "--n must be an integer >= 1, not '1.5'"},
           {"--dump-every x", "--dump-every must be an integer >= 0, not 'x'"},
           {"--target-strain 0", "--target-strain must be a positive number, not '0'"},
           {"--case-index x", "--case-index must be an integer >= 0, not 'x'"},
           {"--strain-rate 1e", "--strain-rate must be a positive number, not '1e'"}}) {
    fs::remove(root / "runner.log");
    EXPECT_EQ(run("--d3 0.06 --no-scatter --no-rate " + args), 2) << args;
    const std::string log = slurp(root / "runner.log");
    EXPECT_NE(log.find("run_study.sh: " + message), std::string::npos) << args << "\n" << log;
    EXPECT_FALSE(fs::exists(root / "study")) << args;
  }
}

TEST_F(RunnerFixture, AnOptionWithoutItsValueIsRefused) {
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--var dt_safety", "--var needs a NAME and a VALUE"},
           {"--var", "--var needs a NAME and a VALUE"},
           {"--var dt_safety --no-report", "--var needs a NAME and a VALUE"},
           {"--jobs", "option --jobs needs a value"},
           {"--study --no-report", "option --study needs a value"}}) {
    fs::remove(root / "runner.log");
    EXPECT_EQ(run("--d3 0.06 --no-scatter --no-rate " + args), 2) << args;
    const std::string log = slurp(root / "runner.log");
    EXPECT_NE(log.find("run_study.sh: " + message), std::string::npos) << args << "\n" << log;
    EXPECT_EQ(log.find("unbound variable"), std::string::npos) << log;
  }
}

TEST_F(RunnerFixture, AVarIsASettingGivenOnceThatTheRunnerDoesNotSet) {
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--var dt_safety 0.2 --var dt_safety 0.3", "--var dt_safety given twice ('0.2', '0.3')"},
           {"--var target_strian 0.1", "--var target_strian 0.1: not a setting of input_scripts/in.fdem_defaults"},
           {"--var thickness 0.01", "--var thickness 0.01: not a setting of input_scripts/in.fdem_defaults"},
           {"--var target_strain 0.1", "--var target_strain 0.1: give --target-strain"},
           {"--var out x", "--var out x: set by run_study.sh for each case"}}) {
    fs::remove(root / "runner.log");
    EXPECT_EQ(run("--d3 0.06 --no-scatter --no-rate " + args), 2) << args;
    const std::string log = slurp(root / "runner.log");
    EXPECT_NE(log.find("run_study.sh: " + message), std::string::npos) << args << "\n" << log;
  }
}

TEST_F(RunnerFixture, ACaseWithDoneButNoCurveIsRunAgain) {
  const fs::path c = root / "study" / "d3_0.06";
  fs::create_directories(c);
  std::ofstream(c / "DONE") << "2024-01-01T00:00:00Z\n";
  ASSERT_EQ(run("--case d3_0.06 --d3 0.06 --target-strain 0.01"), 0) << slurp(root / "runner.log");
  const std::string log = slurp(root / "runner.log");
  EXPECT_EQ(log.find("finished earlier: skipped"), std::string::npos) << log;
  EXPECT_NE(log.find("[d3_0.06] DONE but no curve"), std::string::npos) << log;
  EXPECT_EQ(fdem::study::read_csv_columns((c / "run" / "shear.csv").string()).rows(), 11u);
  EXPECT_NE(slurp(c / "case.json").find("\"status\": \"done\""), std::string::npos);
  // Now finished: skipped.
  ASSERT_EQ(run("--case d3_0.06 --d3 0.06 --target-strain 0.01"), 0);
  EXPECT_NE(slurp(root / "runner.log").find("[d3_0.06] finished earlier: skipped"), std::string::npos);
}

TEST_F(RunnerFixture, ASolverErrorOfSeveralLinesIsPrintedWhole) {
  EXPECT_NE(run("--case d3_0.06 --d3 0.06 --target-strain 0.01 --retry-ranks 0", "FAKE_CHECK_ERROR=1"), 0);
  const std::string log = slurp(root / "runner.log");
  for (const char* line : {"[d3_0.06]   ERROR: fdem/check_settings:",
                           "[d3_0.06]     setting kn = '-1' (normal contact stiffness (N/m)): out of range",
                           "[d3_0.06]     -var target_strian '0.1': the input script has no setting"})
    EXPECT_NE(log.find(line), std::string::npos) << line << "\n" << log;
  EXPECT_EQ(log.find("Total wall time"), std::string::npos) << log;  // the message ends there
}

TEST_F(RunnerFixture, AProgressMonitorThatFailsFailsTheCase) {
  // fdem_case whose monitor fails at once, as with --poll 0 (CLI refusal, exit 105).
  write_exe(root / "case_tool", (std::string("#!/usr/bin/env bash\n[[ $1 == monitor ]] && exit 105\nexec '") +
                                 FDEM_CASE_EXE + "' \"$@\"\n").c_str());
  EXPECT_NE(run("--case d3_0.06 --d3 0.06 --target-strain 0.01 --retry-ranks 0",
                "FDEM_CASE='" + (root / "case_tool").string() + "'"), 0);
  const std::string log = slurp(root / "runner.log");
  EXPECT_NE(log.find("[d3_0.06] the progress monitor (fdem_case monitor --poll 0.2) failed (exit 105)"),
            std::string::npos) << log;
  EXPECT_FALSE(fs::exists(root / "study" / "d3_0.06" / "DONE"));
}

TEST_F(RunnerFixture, ThePapersCaseListIsTheEnsemble) {
  ASSERT_EQ(run("--list --seeds 4"), 0) << slurp(root / "runner.log");
  const auto ensemble = list_lines(slurp(root / "runner.log"));
  fs::remove(root / "runner.log");
  ASSERT_EQ(run(fmt::format("--list --cases '{}/input_scripts/studies/paper.json'", FDEM_SOURCE_DIR)), 0)
      << slurp(root / "runner.log");
  EXPECT_EQ(list_lines(slurp(root / "runner.log")), ensemble);
  EXPECT_EQ(ensemble.size(), 24u);
}

TEST_F(RunnerFixture, ACaseListRunsEveryCaseWithItsPackOptionsAndSettings) {
  std::ofstream(root / "list.json") << R"({"study": "t", "grains": 2, "seeds": 2, "target_strain": 0.01,
    "cases": [{"name": "a", "d3": 0.1, "pack": ["--sand", "toyoura", "--d2", 0]},
              {"name": "b", "d3": 0, "vars": {"pressure": 4e6}}]})";
  const std::string args = fmt::format("--cases '{}/list.json' --no-report --jobs 2", root.string());
  ASSERT_EQ(run(args), 0) << slurp(root / "runner.log");
  for (const char* c : {"a_s1", "a_s2", "b_s1", "b_s2"}) EXPECT_TRUE(fs::exists(root / "study" / c / "DONE")) << c;
  const fs::path a = root / "study" / "a_s2", b = root / "study" / "b_s1";
  EXPECT_NE(slurp(a / "packing" / "pack_args").find("--n 2 --d3 0.1 --seed 2 --sand toyoura --d2 0 --out"),
            std::string::npos) << slurp(a / "packing" / "pack_args");
  EXPECT_EQ(slurp(b / "run" / "pressure_given"), "4000000\n");
  EXPECT_EQ(slurp(a / "run" / "pressure_given"), "\n");
  // The rate of the same inertial number at 4 MPa: twice that at 1 MPa.
  EXPECT_NEAR(std::stod(slurp(b / "run" / "strain_rate_given")) / std::stod(slurp(a / "run" / "strain_rate_given")),
              2.0, 1e-5);
  EXPECT_NE(slurp(a / "case.json").find("\"pack\": \"--sand toyoura --d2 0\""), std::string::npos);
  EXPECT_NE(slurp(b / "case.json").find("\"vars\": \"pressure=4000000\""), std::string::npos);
  EXPECT_FALSE(fs::exists(root / "study" / "d3_0.00"));  // no case of the paper ran
  // Run again: every case is the same run, finished; then the case list's own report.
  ASSERT_EQ(run(fmt::format("--cases '{}/list.json'", root.string())), 0) << slurp(root / "runner.log");
  const std::string log = slurp(root / "runner.log");
  for (const char* c : {"a_s1", "a_s2", "b_s1", "b_s2"})
    EXPECT_NE(log.find(fmt::format("[{}] finished earlier: skipped", c)), std::string::npos) << c;
  const std::string md = slurp(root / "docs" / "t.md");
  EXPECT_NE(md.find("| a | 0.1 | `--sand toyoura --d2 0` | – | 1, 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("**b** against a:"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(root / "docs" / "figures" / "t" / "fig3_stress_volume.png"));
  // The curves the figures draw are results, beside the summary, not in docs/.
  EXPECT_TRUE(fs::exists(root / "results" / "figure_data" / "mean_a.csv"));
  EXPECT_FALSE(fs::exists(root / "docs" / "figures" / "t" / "ensemble"));
  EXPECT_FALSE(fs::exists(root / "docs" / "study.md"));
}

TEST_F(RunnerFixture, ACaseListItCannotRunIsRefusedNamingTheEntry) {
  std::ofstream(root / "bad.json") << R"({"study": "t", "grains": 2, "target_strain": 0.01,
    "cases": [{"name": "a", "d3": 0.1}, {"name": "b", "d3": 0.1, "pack": ["--seed", "3"]}]})";
  EXPECT_EQ(run(fmt::format("--list --cases '{}/bad.json'", root.string())), 2);
  EXPECT_NE(slurp(root / "runner.log").find("cases[1] \"b\": pack option --seed: set by the runner"),
            std::string::npos) << slurp(root / "runner.log");
  std::ofstream(root / "unknown_setting.json") << R"({"study": "t", "grains": 2, "target_strain": 0.01,
    "cases": [{"name": "a", "d3": 0.1, "vars": {"presure": 3e6}}]})";
  EXPECT_EQ(run(fmt::format("--no-report --cases '{}/unknown_setting.json'", root.string())), 2);
  EXPECT_NE(slurp(root / "runner.log").find("case a of " + (root / "unknown_setting.json").string() +
                                            ": setting presure: not a setting of input_scripts/in.fdem_defaults"),
            std::string::npos) << slurp(root / "runner.log");
  EXPECT_EQ(run(fmt::format("--list --seeds 2 --cases '{}/bad.json'", root.string())), 2);
  EXPECT_NE(slurp(root / "runner.log").find("--seeds: the case list"), std::string::npos);
}
