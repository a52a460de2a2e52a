#include "liggghts_plugin/compute_fdem_stress_virial.h"
#include "liggghts_plugin/style_timer.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/fix_fdem_packing.h"

#include "core/periodic.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "pair.h"
#include "update.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <optional>

using namespace LAMMPS_NS;

namespace {
constexpr const char* kStyle = "compute fdem/stress/virial";
}

// Why this equals the Love–Weber sum. With f the force on q from p, d = x_j − x_i the
// sphere-centre vector and c the body centres, the body-centroid branch of a contact is
// l = d + (c_q − x_j) − (c_p − x_i). Summed over contacts, Σ f⊗d is the pair virial W
// that LIGGGHTS tallies anyway, and the rest regroups sphere by sphere into
// −Σ_s F_s ⊗ (x_s − c_s), F_s the total pair force on sphere s:
//     σ A t = W − Σ_s F_s ⊗ (x_s − c_s).
// Forces between spheres of one body cancel between the two terms. The owner of a body
// holds every sphere of it, and fix multisphere has copied each sphere's force to the
// copy it sums (the local atom or the first ghost) for the body's force and torque, so
// each rank adds its own bodies' spheres and one MPI_Allreduce finishes the sum. A plain
// sphere (fix fdem/nve/disc) is its own centre: the second term vanishes, σ A t = W.
//
// compute ID group fdem/stress/virial [thickness T]
// thickness defaults to the packing's (fix fdem/packing); a value given must agree.
ComputeFdemStressVirial::ComputeFdemStressVirial(LAMMPS* lmp, int& iarg, int narg, char** arg)
    : Compute(lmp, iarg, narg, arg) {
  std::optional<double> thickness;
  if (narg - iarg == 2 && !std::strcmp(arg[iarg], "thickness"))
    thickness = force->numeric(FLERR, arg[iarg + 1]);
  else if (narg != iarg)
    error->all(FLERR, fmt::format("Illegal {} command: expected 'compute ID group "
                                  "fdem/stress/virial [thickness T]'", kStyle).c_str());
  iarg = narg;
  thickness_ = fdem::sample_thickness(lmp, kStyle, thickness);
  vector_flag = 1;
  size_vector = NENTRIES;
  extvector = 0;
  // A pressure-like compute: LAMMPS then has the pair style tally its virial on the steps
  // this compute is scheduled for (modify->addstep_compute), and only on those.
  pressflag = 1;
  timeflag = 1;
  vector = new double[NENTRIES]();
}

ComputeFdemStressVirial::~ComputeFdemStressVirial() { delete[] vector; }

void ComputeFdemStressVirial::init() {
  if (!force->pair || !force->pair_match("gran", 0))
    error->all(FLERR, fmt::format("{} needs a granular pair style", kStyle).c_str());
  if (force->newton_pair)
    error->all(FLERR, fmt::format("{} needs 'newton off' (as fix multisphere does)",
                                  kStyle).c_str());
  fdem::BodyView(lmp, kStyle);
}

void ComputeFdemStressVirial::compute_vector() {
  const fdem::ScopedStyleTime timer(kStyle);
  invoked_vector = update->ntimestep;
  if (update->vflag_global != invoked_vector)
    error->all(FLERR, fmt::format("{}: the pair virial was not tallied on step {}: invoke it "
                                  "only on steps it was scheduled for (fix fdem/biaxial, "
                                  "thermo, fix fdem/csv do that)", kStyle,
                                  invoked_vector).c_str());
  const double* w = force->pair->virial;  // this rank's share: xx, yy, zz, xy, xz, yz
  double local[2] = {w[0], w[1]};
  const double len[2] = {domain->xprd, domain->yprd};
  const fdem::BodyView bodies(lmp, kStyle);
  // Contiguous rows (memory->create), read once: one load per value instead of a row
  // pointer and the value.
  const double* const f = atom->nlocal > 0 ? atom->f[0] : nullptr;
  const double* const x = atom->nlocal > 0 ? atom->x[0] : nullptr;
  fdem::for_each_sphere_of_local_bodies(*bodies, [&](int i, const double* c) {
    const std::size_t row = 3 * static_cast<std::size_t>(i);
    for (int d = 0; d < 2; ++d) local[d] -= f[row + d] * fdem::minimum_image(x[row + d] - c[d], len[d]);
  });
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  const double volume = domain->xprd * domain->yprd * thickness_;
  vector[SXX - 1] = global[0] / volume;
  vector[SYY - 1] = global[1] / volume;
  vector[P - 1] = 0.5 * (vector[SXX - 1] + vector[SYY - 1]);
}
