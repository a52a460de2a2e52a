#pragma once
// The one door to what is not LIGGGHTS's public, documented interface.
//
// Every style of the project that needs something LIGGGHTS keeps internal (fix
// multisphere's per-body arrays by their internal names, fields a command must set to
// insert bodies itself, the simulation-time bookkeeping of Update, the per-atom fix fix
// multisphere creates for corner ghosts, ...) goes through this header; each function says
// why it is needed and what it relies on. The file was audited against LIGGGHTS-PUBLIC
// 3.8.0 (LAMMPS of 23 Nov 2013): liggghts_internals.cpp refuses to compile against
// another version until it is audited again. The registration of the styles into the
// packaged library (private maps of Modify and Input) is another such place,
// style_registration.cpp, for the same reason kept on its own; the library functions
// liggghts_fdem replaces with its own (Error's messages, Variable::set) are the third,
// liggghts_interposed.cpp, linked into the executable itself.
#include "lmptype.h"

#include <cstdint>
#include <functional>

namespace LAMMPS_NS {
class Fix;
class FixMultisphere;
class FixPropertyAtom;
class LAMMPS;
class Multisphere;
}  // namespace LAMMPS_NS

namespace fdem::internals {

// Fix multisphere's arrays of this rank's bodies, indexed 0..n-1 (Multisphere's
// extract_double_vector by internal name; a name it does not know is an error here, not
// a null pointer in a style). Body z axes are the world z axis (fdem/insert), so the
// planar quantities are the x, y components and the z component of torques, angular
// momenta, angular velocities and principal moments.
struct BodyArrays {
  int n = 0;
  double** xcm = nullptr;       // centre of mass (wrapped into the box)
  double** vcm = nullptr;       // velocity of the centre of mass
  double** fcm = nullptr;       // force on the body (sum over its spheres)
  double** torque = nullptr;    // torque about the centre of mass
  double** omega = nullptr;     // angular velocity
  double** angmom = nullptr;    // angular momentum
  double** inertia = nullptr;   // principal moments (body frame)
  double** ex_space = nullptr;  // body x axis in the world frame
};
BodyArrays body_arrays(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::FixMultisphere& fms);

std::int64_t body_tag(LAMMPS_NS::FixMultisphere& fms, int body);  // 0 <= body < n
double body_mass(LAMMPS_NS::FixMultisphere& fms, int body);
// Local index of the body with this tag, or −1 (Multisphere's map).
int body_index(LAMMPS_NS::FixMultisphere& fms, int tag);
// Fix multisphere's per-atom body tags (local and ghost atoms, −1 for none): the array
// FixMultisphere::belongs_to(i) reads, protected in the class. Its public extract("body")
// would hand it out too, but counts the atoms' largest tag over all ranks first (a
// collective call), which the per-sphere passes of the styles cannot make.
const int* atom_body_tags(const LAMMPS_NS::FixMultisphere& fms);

// fdem/insert creates the spheres and bodies of a packing itself (fix
// particletemplate/multisphere places random bodies). What a LIGGGHTS insertion does
// internally that it must do too:
//   the per-atom values of every fix that keeps some (Fix::create_attribute: fix
//   multisphere's body ids, fix fdem/rigid2d's bodies and offsets, ...) set for the new
//   atom i, as the create_atoms command does (Fix::set_arrays);
void set_new_atom_fix_values(LAMMPS_NS::LAMMPS* lmp, int i);
//   a body of fix multisphere for the `nspheres` spheres just created (Multisphere's
//   add_body, as fix particletemplate/multisphere adds one): at rest, centre of mass xcm,
//   principal moments `inertia` about the axes ex, ey, ez (world frame), the spheres'
//   offsets from xcm in the body frame, and the directions of translation (fflag) and
//   rotation (tflag) the integration keeps; atom type and density of its spheres;
struct MultisphereBody {
  int nspheres = 0;
  double xcm[3] = {0.0, 0.0, 0.0};
  double r_bound = 0.0;  // bounding radius about xcm
  double mass = 0.0, density = 0.0;
  int atom_type = 0;
  double inertia[3] = {0.0, 0.0, 0.0};
  double ex[3] = {0.0, 0.0, 0.0}, ey[3] = {0.0, 0.0, 0.0}, ez[3] = {0.0, 0.0, 0.0};
  double** displace = nullptr;  // nspheres rows of 3
  bool fflag[3] = {false, false, false}, tflag[3] = {false, false, false};
};
void add_multisphere_body(LAMMPS_NS::FixMultisphere& fms, MultisphereBody& body);
//   the body tags, grain id + 1 (Multisphere's "id_multisphere" array), for the last
//   `count` bodies added on this rank;
void set_last_body_tags(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::FixMultisphere& fms,
                        const int* tags, int count);
//   the global atom count (Atom::natoms, kept by the insertion fixes);
void set_global_atom_count(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::bigint n);
//   Fix::just_created of a fix with per-atom values (fix multisphere, the property/atom
//   of fix fdem/nve/disc): Modify::setup() of the first run calls set_arrays() of such a
//   fix created since the last run for every atom, which would reset each sphere's body
//   id to −1, or its inertia and orientation to the defaults.
void keep_inserted_values(LAMMPS_NS::Fix& fix);

// ComputePairGranLocal refuses to be constructed after the first run unless a restart is
// being read: the check guards the registration of the stock compute, which the project's
// contact collector does not use. The construction is made to see step 0.
void run_as_at_step_zero(LAMMPS_NS::LAMMPS* lmp, const std::function<void()>& construct);

// Update::dt, restored by fix fdem/biaxial from its restart data (LAMMPS restart files do
// not hold the time step): the value alone, as the timestep command sets it, without
// marking it set by the script (Update::timestep_set).
void set_time_step(LAMMPS_NS::LAMMPS* lmp, double dt);

// Update::atime / atimestep, the simulation time at a step (read through the public
// Update::get_cur_time()): LAMMPS restart files hold neither, so fix fdem/biaxial stores
// and restores them, and the CSV time column stays continuous across restarts.
void set_simulation_time(LAMMPS_NS::LAMMPS* lmp, double time, LAMMPS_NS::bigint at_step);

// Ghost images across a periodic boundary move with the box when Domain::deform_vremap
// is set (as by LAMMPS's `fix deform ... remap v`): velocity communication and the pbc wrap
// add the box-length rate to the velocity of an image of an atom of the group. Domain::init
// clears the flag every run and AtomVec::init keeps a copy: fix fdem/biaxial sets both in
// its init, after them.
void remap_image_velocities(LAMMPS_NS::LAMMPS* lmp, int groupbit);

// Fix fdem/rigid2d stores each sphere's body id as its molecule id (Atom::molecule) so that
// `neigh_modify exclude molecule` drops the pairs of one body, the pattern of LAMMPS's
// rigid-body fixes: the fix grows and fills the array, Atom frees it at the end. That needs
// an atom style without molecule ids of its own.
bool atoms_have_molecule_ids(LAMMPS_NS::LAMMPS* lmp);
void use_as_molecule_ids(LAMMPS_NS::LAMMPS* lmp, int* ids);

// The flags LIGGGHTS's normal and tangential models set on a touching pair
// (CONTACT_NORMAL_MODEL | CONTACT_TANGENTIAL_MODEL of its contact_model_constants.h, which
// the packaged headers cannot include): fix contacthistory keeps the history of a flagged
// pair across neighbour-list builds. A constant, not a function, because the lean loop of
// pair_gran_fdem.cpp sets it on every touching pair and step; the version check of
// liggghts_internals.cpp stops the build against another LIGGGHTS as for the rest.
constexpr int kTouchingPairFlags = (1 << 0) | (1 << 2);

// The per-atom fix "cornerghost" fix multisphere creates (flags ghosts that relayed body
// data across a periodic corner); nullptr if this LIGGGHTS has none.
LAMMPS_NS::FixPropertyAtom* corner_ghost_flags(LAMMPS_NS::LAMMPS* lmp);

// The pair style keeps the contact history of the step in its neighbour lists; the
// per-atom copy a restart file stores (fix "contacthistory") is refreshed only when atoms
// are exchanged. Refreshes it, as the write_restart command does.
void refresh_contact_history(LAMMPS_NS::LAMMPS* lmp);

// Fix multisphere's own forward/reverse communication buffers hold at least these many
// doubles per atom (a style that reuses its communication must fit in them).
bool multisphere_comm_fits(const LAMMPS_NS::FixMultisphere& fms, int forward, int reverse);

// The stencils of the lists Neighbor builds at every re-neighbouring, cut to their
// in-plane bins (core/planar_stencil.h): for a rank whose atoms, local and ghost, all have
// one z, called after the bins are set up (Neighbor::setup_bins makes the stencils anew)
// and before the build, i.e. in a fix's pre_neighbor. The bin grid's extents and the
// lists to build are protected members of Neighbor. restore_full_stencils makes them anew
// (Neighbor::setup_bins for the present box, as the run's set-up did).
void keep_in_plane_stencils(LAMMPS_NS::LAMMPS* lmp);
void restore_full_stencils(LAMMPS_NS::LAMMPS* lmp);

}  // namespace fdem::internals
