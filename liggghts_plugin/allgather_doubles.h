#pragma once
// Concatenation, in rank order, of every rank's doubles on every rank: how the
// plugin makes per-body and per-contact data global so that results do not depend on
// the domain decomposition.
#include <mpi.h>

#include <vector>

namespace fdem {

inline std::vector<double> allgather_doubles(const std::vector<double>& mine, MPI_Comm world) {
  int nprocs = 1;
  MPI_Comm_size(world, &nprocs);
  int nsend = static_cast<int>(mine.size());
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&nsend, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; ++p) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> all(displs.back() + counts.back());
  MPI_Allgatherv(mine.data(), nsend, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, world);
  return all;
}

}  // namespace fdem
