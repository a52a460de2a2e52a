#include "liggghts_plugin/liggghts_internals.h"

#include "core/planar_stencil.h"

#include "atom.h"
#include "atom_vec.h"
#include "domain.h"
#include "error.h"
#include "fix_multisphere.h"
#include "fix_property_atom.h"
#include "lammps.h"
#include "modify.h"
#include "multisphere.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "version.h"

#include <fmt/format.h>

#include <cstring>
#include <string_view>

namespace {
// LIGGGHTS-PUBLIC 3.8.0 reports the LAMMPS version it is built on.
constexpr std::string_view kAuditedLammpsVersion = "23 Nov 2013";
static_assert(std::string_view(LAMMPS_VERSION) == kAuditedLammpsVersion,
              "liggghts_internals.cpp was audited against LIGGGHTS-PUBLIC 3.8.0 (LAMMPS 23 Nov "
              "2013): check every function of this file against the new LIGGGHTS sources, then "
              "update kAuditedLammpsVersion");
}  // namespace

namespace fdem::internals {

using namespace LAMMPS_NS;

BodyArrays body_arrays(LAMMPS* lmp, FixMultisphere& fms) {
  Multisphere& ms = fms.data();
  const auto get = [&](const char* name) {
    double** a = ms.extract_double_vector(name);
    if (!a && ms.n_body() > 0)
      lmp->error->one(FLERR, fmt::format("fix multisphere has no body array '{}' (not "
                                         "LIGGGHTS 3.8.0?)", name).c_str());
    return a;
  };
  BodyArrays b;
  b.n = ms.n_body();
  b.xcm = get("xcm");
  b.vcm = get("vcm");
  b.fcm = get("fcm");
  b.torque = get("torque");
  b.omega = get("omega");
  b.angmom = get("angmom");
  b.inertia = get("inertia");
  b.ex_space = get("ex_space");
  return b;
}

std::int64_t body_tag(FixMultisphere& fms, int body) { return fms.data().tag(body); }

double body_mass(FixMultisphere& fms, int body) { return fms.data().mass(body); }

int body_index(FixMultisphere& fms, int tag) { return fms.data().map(tag); }

namespace {
// A derived class may name a protected member of its base: &Peek::body_ is a pointer to
// FixMultisphere's member, usable on any FixMultisphere.
struct MultisphereBodyMember : FixMultisphere {
  static constexpr int* FixMultisphere::*kBody = &MultisphereBodyMember::body_;
};
}  // namespace

const int* atom_body_tags(const FixMultisphere& fms) { return fms.*MultisphereBodyMember::kBody; }

void set_new_atom_fix_values(LAMMPS* lmp, int i) {
  for (int f = 0; f < lmp->modify->nfix; ++f)
    if (lmp->modify->fix[f]->create_attribute) lmp->modify->fix[f]->set_arrays(i);
}

void add_multisphere_body(FixMultisphere& fms, MultisphereBody& b) {
  double zero[3] = {0.0, 0.0, 0.0};  // offset to the bounding sphere, velocity, angular velocity
  fms.data().add_body(b.nspheres, b.xcm, zero, b.r_bound, zero, zero, b.mass, b.density,
                      b.atom_type, 1, b.inertia, b.ex, b.ey, b.ez, b.displace, b.fflag, b.tflag);
}

void set_last_body_tags(LAMMPS* lmp, FixMultisphere& fms, const int* tags, int count) {
  Multisphere& ms = fms.data();
  int len1 = 0, len2 = 0;
  int* id = static_cast<int*>(ms.extract("id_multisphere", len1, len2));
  if (!id) lmp->error->one(FLERR, "fix multisphere's body ids (id_multisphere) are not accessible");
  const int n = ms.n_body();
  for (int k = 0; k < count; ++k) id[n - count + k] = tags[k];
}

void set_global_atom_count(LAMMPS* lmp, bigint n) { lmp->atom->natoms = n; }

void keep_inserted_values(Fix& fix) { fix.just_created = 0; }

void run_as_at_step_zero(LAMMPS* lmp, const std::function<void()>& construct) {
  const bigint step = lmp->update->ntimestep;
  lmp->update->ntimestep = 0;
  construct();
  lmp->update->ntimestep = step;
}

void set_time_step(LAMMPS* lmp, double dt) { lmp->update->dt = dt; }

void set_simulation_time(LAMMPS* lmp, double time, bigint at_step) {
  lmp->update->atime = time;
  lmp->update->atimestep = at_step;
}

void remap_image_velocities(LAMMPS* lmp, int groupbit) {
  lmp->domain->deform_vremap = 1;
  lmp->domain->deform_groupbit = groupbit;
  lmp->atom->avec->init();
}

bool atoms_have_molecule_ids(LAMMPS* lmp) {
  return lmp->atom->molecular || lmp->atom->molecule_flag;
}

void use_as_molecule_ids(LAMMPS* lmp, int* ids) {
  lmp->atom->molecule_flag = 1;
  lmp->atom->molecule = ids;
}

FixPropertyAtom* corner_ghost_flags(LAMMPS* lmp) {
  const int f = lmp->modify->find_fix("cornerghost");
  return f >= 0 ? dynamic_cast<FixPropertyAtom*>(lmp->modify->fix[f]) : nullptr;
}

void refresh_contact_history(LAMMPS* lmp) {
  for (int i = 0; i < lmp->modify->nfix; ++i)
    if (std::strcmp(lmp->modify->fix[i]->style, "contacthistory") == 0)
      lmp->modify->fix[i]->setup_pre_exchange();
}

bool multisphere_comm_fits(const FixMultisphere& fms, int forward, int reverse) {
  return fms.comm_forward >= forward && fms.comm_reverse >= reverse;
}

namespace {
struct NeighborBinMembers : Neighbor {
  static constexpr int Neighbor::*kMbinx = &NeighborBinMembers::mbinx;
  static constexpr int Neighbor::*kMbiny = &NeighborBinMembers::mbiny;
  static constexpr int* Neighbor::*kBlist = &NeighborBinMembers::blist;
};
}  // namespace

void keep_in_plane_stencils(LAMMPS* lmp) {
  Neighbor& nb = *lmp->neighbor;
  const int* blist = nb.*NeighborBinMembers::kBlist;
  for (int b = 0; b < nb.n_blist(); ++b) {
    NeighList& list = *nb.lists[blist[b]];
    // A list of ghosts' neighbours walks stencilxyz alongside: left whole.
    if (list.stencil && !list.ghostflag)
      list.nstencil = fdem::keep_in_plane_offsets(list.stencil, list.nstencil,
                                                  nb.*NeighborBinMembers::kMbinx,
                                                  nb.*NeighborBinMembers::kMbiny);
  }
}

void restore_full_stencils(LAMMPS* lmp) { lmp->neighbor->setup_bins(); }

}  // namespace fdem::internals
