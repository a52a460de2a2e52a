#include "liggghts_plugin/fix_fdem_neighbor_trigger.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/fdem_neighbor.h"
#include "liggghts_plugin/liggghts_internals.h"
#include "liggghts_plugin/style_timer.h"

#include "core/affine_neighbour_trigger.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "neighbor.h"
#include "update.h"

#include <mpi.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/neighbor_trigger";
}  // namespace

// fix ID group fdem/neighbor_trigger [stencil planar|full]
//
// The fix decides when the lists are rebuilt: it turns LAMMPS's own distance check off
// (which measures the affine motion too, so that a cell of twice the size rebuilds twice
// as often for the same strain) and asks for a rebuild, through next_reneighbor, at the
// step an atom's non-affine displacement since the last build reaches the trigger
// distance of core/affine_neighbour_trigger.h, which keeps every contact in the lists.
// Before each build it also cuts the bins the build visits to the atoms' one z layer
// when they have one (core/planar_stencil.h), and has the lists built from bins in rows
// (FdemNeighbor): the same lists, without the walk over the empty layers above and below
// a quasi-2D sample, and without LAMMPS's linked bins. `stencil full` leaves both to
// LIGGGHTS.
FixFdemNeighborTrigger::FixFdemNeighborTrigger(LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg) {
  const bool keyword = narg == 5 && std::strcmp(arg[3], "stencil") == 0;
  if (narg != 3 && !(keyword && (std::strcmp(arg[4], "planar") == 0 || std::strcmp(arg[4], "full") == 0)))
    error->all(FLERR, fmt::format("Illegal {} command: expected 'fix ID all "
                                  "fdem/neighbor_trigger [stencil planar|full]'", kStyle).c_str());
  planar_stencil_ = !keyword || std::strcmp(arg[4], "planar") == 0;
  force_reneighbor = 1;
  next_reneighbor = -1;
}

int FixFdemNeighborTrigger::setmask() { return PRE_NEIGHBOR | POST_INTEGRATE; }

void FixFdemNeighborTrigger::init() {
  if (domain->triclinic)
    error->all(FLERR, fmt::format("{} needs an orthogonal box", kStyle).c_str());
  // The integrator places the spheres before the lists are built: the positions of the
  // build are read after it.
  fdem::require_after_integrator(lmp, this, kStyle);
  // init() can come twice before a run ends (write_restart calls it too): the settings
  // set aside are the user's, from the first.
  if (!overriding_) {
    every_ = neighbor->every;
    delay_ = neighbor->delay;
    dist_check_ = neighbor->dist_check;
    overriding_ = true;
  }
  neighbor->dist_check = 0;
  neighbor->delay = 0;
  neighbor->every = std::numeric_limits<int>::max();
  if (auto* rows = dynamic_cast<FdemNeighbor*>(neighbor)) rows->use_liggghts_build(!planar_stencil_);
}

// Each run ends with LAMMPS's settings back, so that a run after `unfix` checks the
// distance again; the next run's init() takes them over anew.
void FixFdemNeighborTrigger::post_run() {
  if (!overriding_) return;
  neighbor->every = every_;
  neighbor->delay = delay_;
  neighbor->dist_check = dist_check_;
  if (auto* rows = dynamic_cast<FdemNeighbor*>(neighbor)) rows->use_liggghts_build(false);
  overriding_ = false;
}

// The set-up's build names how the builds of the run find the pairs (rank 0's), when
// that differs from the last run's.
void FixFdemNeighborTrigger::setup_pre_neighbor() {
  pre_neighbor();
  if (comm->me != 0 || !stencils_cut_) return;
  const auto* rows = dynamic_cast<FdemNeighbor*>(neighbor);
  const std::string line = fmt::format(
      "fdem: neighbour-list builds walk the atoms' one z layer of bins{} (stencil planar)\n",
      rows && rows->builds_in_rows() ? ", kept in rows" : "");
  if (line == announced_) return;
  if (screen) std::fputs(line.c_str(), screen);
  if (logfile) std::fputs(line.c_str(), logfile);
  announced_ = line;
}

void FixFdemNeighborTrigger::pre_neighbor() {
  const fdem::ScopedStyleTime timer(kStyle);
  double** x = atom->x;
  const int n = atom->nlocal;
  // One z for this rank's atoms, ghosts included (the bins a build walks hold both).
  const int nall = n + atom->nghost;
  bool planar = planar_stencil_;
  for (int i = 1; i < nall && planar; ++i) planar = x[i][2] == x[0][2];
  if (planar) {
    fdem::internals::keep_in_plane_stencils(lmp);
  } else if (stencils_cut_) {
    fdem::internals::restore_full_stencils(lmp);
  }
  stencils_cut_ = planar;
  x_build_.resize(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) x_build_[3 * static_cast<std::size_t>(i) + d] = x[i][d];
  for (int d = 0; d < 3; ++d) {
    lo_build_[d] = domain->boxlo[d];
    len_build_[d] = domain->prd[d];
  }
}

// After the drift of the step and before LAMMPS decides whether to rebuild.
void FixFdemNeighborTrigger::post_integrate() {
  const fdem::ScopedStyleTime timer(kStyle);
  const Eigen::Vector3d stretch(domain->prd[0] / len_build_[0], domain->prd[1] / len_build_[1],
                                domain->prd[2] / len_build_[2]);
  const Eigen::Vector3d lo_now(domain->boxlo[0], domain->boxlo[1], domain->boxlo[2]);
  const Eigen::Vector3d lo_build(lo_build_[0], lo_build_[1], lo_build_[2]);
  const double trigger = fdem::affine_trigger_distance(neighbor->skin, neighbor->cutneighmax, stretch);
  const int n = std::min<int>(atom->nlocal, static_cast<int>(x_build_.size() / 3));
  // The largest |w|² of the rank's atoms, over all of them without a test per atom: a
  // step that rebuilds is rare, and a loop that may stop at every atom runs slower than
  // one that never does. (Rows of atom->x are contiguous, memory->create.)
  const double* const x = n > 0 ? atom->x[0] : nullptr;
  double largest_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double* const xi = x + 3 * static_cast<std::size_t>(i);
    const double* const b = &x_build_[3 * static_cast<std::size_t>(i)];
    const Eigen::Vector3d w = fdem::non_affine_displacement({xi[0], xi[1], xi[2]}, {b[0], b[1], b[2]},
                                                            lo_now, lo_build, stretch);
    largest_sq = std::max(largest_sq, w.squaredNorm());
  }
  int flag = trigger <= 0.0 || n != atom->nlocal || largest_sq > trigger * trigger;
  int any = 0;
  MPI_Allreduce(&flag, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) next_reneighbor = update->ntimestep;
}
