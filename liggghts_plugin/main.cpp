// liggghts_fdem: the stock LIGGGHTS driver plus the project's styles. Command-line
// options (-in, -var, -log, -echo, -screen, ...) are parsed by LAMMPS itself, so it
// behaves exactly like /usr/bin/liggghts for any input script.
#include "liggghts_plugin/style_registration.h"
#include "liggghts_plugin/style_timer.h"

#include "input.h"
#include "lammps.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>

// LIGGGHTS reports an error found on one rank (error->one: "Neighbor list overflow", a
// file that cannot be opened) by printing it to the screen (not to the log file) and
// calling MPI_Abort, which ends the process with the screen and the log still in their
// buffers: the run stopped and said nothing. This MPI_Abort flushes every stream first
// (the MPI profiling interface: PMPI_Abort is the library's own). libliggghts's calls
// resolve to it, as the executable's definitions come first.
extern "C" int MPI_Abort(MPI_Comm comm, int errorcode) {
  std::fflush(nullptr);
  return PMPI_Abort(comm, errorcode);
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  fdem::register_fdem_styles(lmp);
  lmp->input->file();
  // For bench/bench_plugin.sh: time spent in the project's styles.
  if (std::getenv("FDEM_STYLE_TIMES")) fdem::report_style_times(MPI_COMM_WORLD, stdout);
  delete lmp;
  MPI_Finalize();
  return 0;
}
