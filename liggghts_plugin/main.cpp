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
