#include "liggghts_plugin/fdem_restart_file.h"

#include "liggghts_plugin/call_core.h"
#include "liggghts_plugin/restart_seal.h"

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "input.h"

#include <mpi.h>

#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <vector>

using namespace LAMMPS_NS;

namespace {

// `text` of rank 0 on every rank.
std::string broadcast(const std::string& text, MPI_Comm world, int me) {
  int n = me == 0 ? static_cast<int>(text.size()) : 0;
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  std::vector<char> buf(text.begin(), text.end());
  buf.resize(static_cast<std::size_t>(n));
  MPI_Bcast(buf.data(), n, MPI_CHAR, 0, world);
  return std::string(buf.begin(), buf.end());
}

}  // namespace

namespace fdem {

void seal_restart_file(LAMMPS* lmp, const std::string& file, const char* caller) {
  if (lmp->comm->me != 0) return;
  call_core(lmp, FLERR, FailingRanks::kOne,
            fmt::format("{}: cannot seal restart file {}", caller, file), [&] {
              write_restart_seal(file, lmp->comm->nprocs,
                                 {lmp->comm->procgrid[0], lmp->comm->procgrid[1],
                                  lmp->comm->procgrid[2]});
            });
}

}  // namespace fdem

// fdem/check_restart FILE
//
// Checked on rank 0 and the verdict sent to every rank, which all stop together
// (error->all) if the file is refused: never one rank reading a file the others wait for.
void FdemCheckRestart::command(int narg, char** arg) {
  if (narg != 1) error->all(FLERR, "Illegal fdem/check_restart command: expected 'fdem/check_restart FILE'");
  const std::string file = arg[0];
  fdem::RestartSeal seal;
  std::string problem;
  if (comm->me == 0) problem = fdem::restart_seal_problem(file, &seal);
  problem = broadcast(problem, world, comm->me);
  if (!problem.empty()) error->all(FLERR, ("fdem/check_restart: " + problem).c_str());
  int grid[4] = {seal.nprocs, seal.procgrid[0], seal.procgrid[1], seal.procgrid[2]};
  MPI_Bcast(grid, 4, MPI_INT, 0, world);
  std::string note;
  // The domain decomposition decides the order in which every rank sums its contact
  // forces: a run resumed on as many ranks continues the interrupted one bit for bit
  // only on its processor grid (the grid LAMMPS would choose follows the box's aspect,
  // which the shear changes).
  if (grid[0] == comm->nprocs && grid[1] * grid[2] * grid[3] == comm->nprocs && !domain->box_exist) {
    input->one(fmt::format("processors {} {} {}", grid[1], grid[2], grid[3]).c_str());
    note = fmt::format("; the processor grid of the run that wrote it, {} by {} by {}", grid[1],
                       grid[2], grid[3]);
  } else if (grid[0] != comm->nprocs) {
    note = fmt::format("; written on {} ranks, read on {}: the run continues the interrupted "
                       "one to round-off, not bit for bit", grid[0], comm->nprocs);
  }
  if (comm->me == 0) {
    const std::string line = fmt::format("fdem/check_restart: {} is intact ({} bytes, sha256 {}){}\n",
                                         file, seal.size, seal.sha256, note);
    if (screen) std::fputs(line.c_str(), screen);
    if (logfile) std::fputs(line.c_str(), logfile);
  }
}

// fdem/seal_restart FILE
void FdemSealRestart::command(int narg, char** arg) {
  if (narg != 1) error->all(FLERR, "Illegal fdem/seal_restart command: expected 'fdem/seal_restart FILE'");
  fdem::seal_restart_file(lmp, arg[0], "fdem/seal_restart");
  MPI_Barrier(world);
}
