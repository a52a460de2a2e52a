#pragma once
// One case of the batch runner run to its end (docs/study_howto.md, "Interrupting and
// resuming"): skipped if finished; else packed (a rate case takes its reference's
// packing), then the solver is run under mpirun from the newest sealed restart of any
// attempt (or the reference's consolidated state, for a rate case), with the progress
// monitor beside it; the attempts' curves are merged, the target checked, case.json,
// DONE and the published copy written. A solver that fails is retried once from its
// newest restart on --retry-ranks ranks.
#include "postproc/study/study_plan.h"

#include <string>
#include <vector>

#include <sys/types.h>

namespace fdem::study {

// How the solver is started: "mpirun -np RANKS" and its options, or nothing (FDEM_NO_MPI=1).
struct MpiLaunch {
  bool no_mpi = false;
  std::string mpirun = "mpirun";
  int ranks = 1, cpus = 1;
  bool as_root = false;
};

// The words before the solver: as root --allow-run-as-root, more ranks than CPUs
// --oversubscribe, and always --bind-to none. OpenMPI binds the ranks of every mpirun from
// core 0 on, as if it had the machine to itself: two cases started by separate runners
// (array tasks on one node, two terminals, --jobs 2) would share core 0 while the other
// cores idle, each at half speed (bench/bench_job_binding.sh). A case cannot know what else
// runs beside it, and the kernel spreads unbound ranks over idle cores by itself.
std::vector<std::string> mpirun_prefix(const MpiLaunch& m);

// `ranks` ranks on this machine: its CPUs (the affinity mask), as root or not, and
// FDEM_NO_MPI=1 for the solver without mpirun.
MpiLaunch mpi_launch_here(const std::string& mpirun, int ranks);

// Whether a case whose solver failed on `ranks` ranks is tried again on `retry_ranks`
// (fewer, and not 0): a multisphere body can be lost in LIGGGHTS's body exchange between
// ranks (docs/known_issues.md).
bool retry_on_fewer_ranks(int ranks, int retry_ranks);

// fourier_gen pack of case `c` (--n, its D3 and seed, then its own options) into `out`,
// its output into `log`: the exit status.
int pack_case(const StudyPlan& p, const CaseLine& c, const std::string& out, const std::string& log);

// Runs case `c` of plan `p` (with its retry): 0 finished, 1 not (said on stderr), 130
// stopped by a signal. `case_tool` is the fdem_case the monitor is run with;
// `reference_job`, the process running a rate case's reference (0: none), whose
// consolidated state it waits for.
int run_planned_case(const StudyPlan& p, const PlannedCase& c, const std::string& case_tool, pid_t reference_job);

}  // namespace fdem::study
