#include "liggghts_plugin/fix_fdem_restart.h"

#include "liggghts_plugin/allgather_doubles.h"
#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/fdem_restart_file.h"
#include "liggghts_plugin/liggghts_internals.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"
#include "write_restart.h"

#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <map>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/restart";
// Layout of this fix's data in a restart file; a file of another layout is refused.
constexpr double kLayoutVersion = 1.0;
constexpr int kPerBody = 4;  // id, fx, fy, tz
}  // namespace

// fix ID group fdem/restart N FILE   ('*' in FILE = the step)
FixFdemRestart::FixFdemRestart(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 5)
    error->all(FLERR, fmt::format("Illegal {} command: expected 'fix ID group fdem/restart N "
                                  "FILE'", kStyle).c_str());
  nevery = force->inumeric(FLERR, arg[3]);
  if (nevery < 1)
    error->all(FLERR, fmt::format("Illegal {} command: N = {} must be >= 1", kStyle,
                                  arg[3]).c_str());
  pattern_ = arg[4];
  if (pattern_.find('*') == std::string::npos)
    error->all(FLERR, fmt::format("Illegal {} command: FILE '{}' needs a '*' for the step",
                                  kStyle, pattern_).c_str());
  restart_global = 1;
}

int FixFdemRestart::setmask() { return END_OF_STEP; }

void FixFdemRestart::init() {
  // The file must hold the state the next step starts from: every other fix's end of
  // step (the box move, the servo) must have happened before it is written.
  bool after_me = false;
  for (int i = 0; i < modify->nfix; ++i) {
    if (modify->fix[i] == this) {
      after_me = true;
      continue;
    }
    if (after_me && (modify->fmask[i] & END_OF_STEP) && modify->fix[i]->nevery > 0)
      error->all(FLERR, fmt::format("{}: fix '{}' ({}) acts at the end of a step and is defined "
                                    "after fix '{}': define {} last", kStyle, modify->fix[i]->id,
                                    modify->fix[i]->style, id, kStyle).c_str());
  }
  fdem::BodyView(lmp, kStyle);
}

bool FixFdemRestart::writes_now(LAMMPS* lmp) {
  for (int i = 0; i < lmp->modify->nfix; ++i)
    if (auto* f = dynamic_cast<FixFdemRestart*>(lmp->modify->fix[i]))
      if (lmp->update->ntimestep % f->nevery == 0) return true;
  return false;
}

// The run resumed from a restart file starts with the setup of LAMMPS's `run`
// (Verlet::setup): atoms wrapped into the box, exchanged, sorted, new ghosts and new
// neighbour lists, built on the positions of the file. The interrupted run had built its
// lists at an earlier step, on earlier positions: other bins, another order of the atoms
// and of their neighbours, so another order of summation of the contact forces
// (round-off, which the packing's chaos amplifies), and LIGGGHTS keeps a pair's contact
// history across a rebuild only if the pair touches at that moment (a pair touching at
// the step's force computation but separated by the box move loses it at the resumed
// setup). Doing the same re-neighbouring here, on the same positions, gives both runs the
// same atoms, ghosts, lists and histories: the steps after the file are the same
// arithmetic. The same calls as Verlet::setup of LIGGGHTS 3.8.0, in its order.
void FixFdemRestart::reneighbour_as_a_resumed_run_will(LAMMPS* lmp) {
  std::vector<FixFdemRestart*> writers;
  for (int i = 0; i < lmp->modify->nfix; ++i)
    if (auto* f = dynamic_cast<FixFdemRestart*>(lmp->modify->fix[i]))
      if (lmp->update->ntimestep % f->nevery == 0) writers.push_back(f);
  if (writers.empty() || writers.front()->reneighboured_step_ == lmp->update->ntimestep) return;
  for (FixFdemRestart* f : writers) f->reneighboured_step_ = lmp->update->ntimestep;
  lmp->atom->setup();
  lmp->modify->setup_pre_exchange();
  lmp->domain->pbc();
  lmp->domain->reset_box();
  lmp->comm->setup();
  if (lmp->neighbor->style) lmp->neighbor->setup_bins();
  lmp->comm->exchange();
  if (lmp->atom->sortfreq > 0) lmp->atom->sort();
  lmp->comm->borders();
  lmp->modify->setup_pre_neighbor();
  lmp->neighbor->build();
}

// Written under a temporary name and renamed when every rank has finished, so that a
// file under its final name is complete (a run killed while writing leaves FILE.tmp).
void FixFdemRestart::end_of_step() {
  std::string name = pattern_;
  name.replace(name.find('*'), 1, std::to_string(update->ntimestep));
  const std::string tmp = name + ".tmp";
  // Normally done by fix fdem/biaxial right after its box move; else here.
  reneighbour_as_a_resumed_run_will(lmp);
  // The pair style keeps the contact history of the step in its neighbour lists; the
  // per-atom copy that a restart file stores is refreshed only when atoms are exchanged.
  // Refresh it now (the write_restart command does the same through setup_pre_exchange).
  fdem::internals::refresh_contact_history(lmp);
  write_with_atoms_in_the_box(tmp);
  MPI_Barrier(world);
  if (comm->me == 0 && std::rename(tmp.c_str(), name.c_str()) != 0)
    error->one(FLERR, fmt::format("{}: cannot rename {} to {}", kStyle, tmp, name).c_str());
  // Then its seal (size, SHA-256, ranks): FILE.sum under its name vouches for FILE whole.
  fdem::seal_restart_file(lmp, name, kStyle);
}

// read_restart keeps only the atoms inside the box and stops with "Did not assign all
// atoms correctly" otherwise. LAMMPS wraps atoms into the box only when it rebuilds the
// neighbour lists; in between, the box shrinks under the spheres and a rigid body places
// its spheres in the image nearest their last position, so at the step of a file a
// sphere may lie outside. The file gets every atom wrapped into the box (position and
// image flag: the same point of the periodic system); the run keeps its own, which its
// ghosts and neighbour lists were built from.
void FixFdemRestart::write_with_atoms_in_the_box(const std::string& file) {
  struct Saved {
    int i;
    std::array<double, 3> x;
    tagint image;
  };
  double** x = atom->x;
  tagint* image = atom->image;
  std::vector<Saved> saved;
  for (int i = 0; i < atom->nlocal; ++i) {
    const Saved before{i, {x[i][0], x[i][1], x[i][2]}, image[i]};
    domain->remap(x[i], image[i]);
    if (image[i] != before.image) saved.push_back(before);
  }
  WriteRestart writer(lmp);
  writer.write(const_cast<char*>(file.c_str()));
  for (const Saved& s : saved) {
    std::copy(s.x.begin(), s.x.end(), x[s.i]);
    image[s.i] = s.image;
  }
}

// Velocity Verlet opens every step with a half kick from the body forces of the step
// before. A run started from a restart file would recompute them at the positions the box
// move has already changed and with the end-of-step velocities in the dashpots; storing
// them makes the resumed run take the same first half kick as the uninterrupted one.
void FixFdemRestart::write_restart(FILE* fp) {
  const fdem::BodyView view(lmp, kStyle);
  const fdem::GrainBodies& bodies = *view;
  std::vector<double> mine;
  mine.reserve(kPerBody * bodies.n());
  for (int b = 0; b < bodies.n(); ++b)
    if (bodies.owns(b))
      mine.insert(mine.end(), {double(bodies.body_id(b)), bodies.net_force(b)[0], bodies.net_force(b)[1],
                               bodies.torque_z(b)});
  const std::vector<double> all = fdem::allgather_doubles(mine, world);
  if (comm->me != 0) return;
  const double head[3] = {kLayoutVersion, double(update->ntimestep),
                          double(all.size() / kPerBody)};
  const int size = static_cast<int>(sizeof(head) + all.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(head, sizeof(head), 1, fp);
  fwrite(all.data(), sizeof(double), all.size(), fp);
}

void FixFdemRestart::restart(char* buf) {
  // LAMMPS hands a fix its bytes without their count: the layout version comes first,
  // then the step and the number of bodies.
  const double* d = reinterpret_cast<const double*>(buf);
  if (d[0] != kLayoutVersion || !(d[2] >= 0))
    error->all(FLERR, fmt::format("{}: the restart file holds fix data of another layout "
                                  "(version {}; this build reads version {})", kStyle, d[0],
                                  kLayoutVersion).c_str());
  restored_step_ = static_cast<bigint>(d[1]);
  restored_.assign(d + 3, d + 3 + kPerBody * static_cast<std::size_t>(d[2]));
}

void FixFdemRestart::restore_forces_now(LAMMPS* lmp) {
  for (int i = 0; i < lmp->modify->nfix; ++i)
    if (auto* f = dynamic_cast<FixFdemRestart*>(lmp->modify->fix[i])) f->restore_forces();
}

void FixFdemRestart::setup(int) { restore_forces(); }

void FixFdemRestart::restore_forces() {
  if (restored_step_ < 0) return;
  if (restored_step_ != update->ntimestep)
    error->all(FLERR, fmt::format("{}: body forces of step {} restored at step {}", kStyle,
                                  restored_step_, update->ntimestep).c_str());
  // The setup has just recomputed the forces (and the integrator summed them into its
  // bodies); replace them with the stored ones of the interrupted run.
  const fdem::BodyView view(lmp, kStyle);
  fdem::GrainBodies& bodies = *view;
  std::map<std::int64_t, int> local;
  for (int b = 0; b < bodies.n(); ++b) local[bodies.body_id(b)] = b;
  bigint found_local = 0, found = 0;
  for (std::size_t k = 0; k < restored_.size(); k += kPerBody) {
    const auto it = local.find(static_cast<std::int64_t>(restored_[k]));
    if (it == local.end()) continue;
    bodies.set_force(it->second, {restored_[k + 1], restored_[k + 2]}, restored_[k + 3]);
    found_local += bodies.owns(it->second);
  }
  MPI_Allreduce(&found_local, &found, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const bigint stored = static_cast<bigint>(restored_.size() / kPerBody);
  if (found != stored || found != bodies.n_all())
    error->all(FLERR, fmt::format("{}: restart holds the forces of {} bodies, the run has {} "
                                  "({} matched)", kStyle, stored, bodies.n_all(), found).c_str());
  restored_step_ = -1;
  restored_.clear();
}
