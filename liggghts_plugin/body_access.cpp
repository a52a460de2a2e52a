#include "liggghts_plugin/body_access.h"

#include "liggghts_plugin/allgather_doubles.h"
#include "liggghts_plugin/box_servo.h"
#include "liggghts_plugin/fix_fdem_nve_disc.h"
#include "liggghts_plugin/fix_fdem_rigid2d.h"
#include "liggghts_plugin/liggghts_internals.h"

#include "core/periodic.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_multisphere.h"
#include "lammps.h"
#include "modify.h"

#include <mpi.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace fdem {

using namespace LAMMPS_NS;

BodyView::BodyView(LAMMPS* lmp, const char* caller) : lmp_(lmp) {
  const int n_ms = lmp->modify->n_fixes_style("multisphere");
  const int n_discs = lmp->modify->n_fixes_style("fdem/nve/disc");
  const int n_rigid = lmp->modify->n_fixes_style("fdem/rigid2d");
  if (n_ms + n_discs + n_rigid != 1)
    lmp->error->all(FLERR, fmt::format("{} requires exactly one integrator of the grains: fix "
                                       "multisphere, fdem/nve/disc or fdem/rigid2d (found {}, "
                                       "{} and {})", caller, n_ms, n_discs, n_rigid).c_str());
  if (n_rigid == 1) {
    rigid_ = static_cast<FixFdemRigid2d*>(lmp->modify->find_fix_style("fdem/rigid2d", 0));
    n_ = rigid_->n_bodies();
    owned_begin_ = rigid_->first_owned();
    owned_end_ = owned_begin_ + rigid_->n_owned();
    xcm_ = rigid_->centres();
    vcm_ = rigid_->velocities();
    fcm_ = rigid_->forces();
    torque_ = rigid_->torques();
    omega_ = rigid_->omegas();
  } else if (n_ms == 1) {
    ms_ = static_cast<FixMultisphere*>(lmp->modify->find_fix_style("multisphere", 0));
    const internals::BodyArrays a = internals::body_arrays(lmp, *ms_);
    n_ = a.n;
    xcm_ = a.xcm;
    vcm_ = a.vcm;
    fcm_ = a.fcm;
    torque_ = a.torque;
    omega_ = a.omega;
    angmom_ = a.angmom;
    inertia_ = a.inertia;
    ex_space_ = a.ex_space;
  } else {
    // A plain sphere is its own body: the per-body arrays are the per-atom ones.
    discs_ = static_cast<FixFdemNveDisc*>(lmp->modify->find_fix_style("fdem/nve/disc", 0));
    Atom* atom = lmp->atom;
    n_ = atom->nlocal;
    xcm_ = atom->x;
    vcm_ = atom->v;
    fcm_ = atom->f;
    torque_ = atom->torque;
    omega_ = atom->omega;
  }
}

Fix* BodyView::integrator_fix() const {
  if (rigid_) return rigid_;
  return ms_ ? static_cast<Fix*>(ms_) : static_cast<Fix*>(discs_);
}

std::int64_t BodyView::id(int b) const {
  if (rigid_) return b + 1;
  return ms_ ? internals::body_tag(*ms_, b) : lmp_->atom->tag[b];
}

double BodyView::mass(int b) const {
  if (rigid_) return rigid_->mass(b);
  return ms_ ? internals::body_mass(*ms_, b) : lmp_->atom->rmass[b];
}

// fdem/insert keeps a body's z axis along the world z axis, so its third principal
// moment is the one about z.
double BodyView::inertia_z(int b) const {
  if (rigid_) return rigid_->inertia(b);
  return ms_ ? inertia_[b][2] : discs_->inertia(b);
}

double BodyView::angle(int b) const {
  if (rigid_) return std::remainder(rigid_->angle(b), 2.0 * M_PI);
  return ms_ ? std::atan2(ex_space_[b][1], ex_space_[b][0])
             : std::remainder(discs_->angle(b), 2.0 * M_PI);
}

std::int64_t BodyView::n_all() const {
  if (ms_) return ms_->n_body_all();
  if (rigid_) return rigid_->n_bodies();
  return lmp_->atom->natoms;
}

void BodyView::add_after_final_kick(int b, double fx, double fy, double tz, double dtf) const {
  const double m = mass(b);
  vcm_[b][0] += dtf * fx / m;
  vcm_[b][1] += dtf * fy / m;
  fcm_[b][0] += fx;
  fcm_[b][1] += fy;
  torque_[b][2] += tz;
  if (ms_) {
    // Fix multisphere integrates the angular momentum; ω_z = L_z / I_z (z principal).
    angmom_[b][2] += dtf * tz;
    omega_[b][2] = angmom_[b][2] / inertia_[b][2];
  } else {
    omega_[b][2] += dtf * tz / inertia_z(b);
  }
}

void BodyView::set_force(int b, double fx, double fy, double tz) const {
  fcm_[b][0] = fx;
  fcm_[b][1] = fy;
  torque_[b][2] = tz;
}

std::int64_t BodyView::body_of_atom(int i) const {
  if (rigid_) return rigid_->body_id(i);
  return ms_ ? ms_->belongs_to(i) : lmp_->atom->tag[i];
}

const int* BodyView::rigid_body_ids() const {
  return rigid_ ? rigid_->body_ids() : nullptr;
}

double* const* BodyView::rigid_centres() const { return rigid_ ? rigid_->centres() : nullptr; }

int BodyView::n_local_atoms() const { return lmp_->atom->nlocal; }

void BodyView::for_each_sphere_of_other_bodies(
    const std::function<void(int, const double*)>& visit) const {
  Atom* atom = lmp_->atom;
  if (!ms_) {
    for (int i = 0; i < atom->nlocal; ++i) visit(i, atom->x[i]);
    return;
  }
  // The owner of a body holds every sphere of it as local atom or ghost; each sphere
  // once, in its local atom or first ghost (Domain::is_owned_or_first_ghost), the copy
  // fix multisphere sums.
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; ++i) {
    const int body = ms_->belongs_to(i);
    const int b = body >= 0 ? internals::body_index(*ms_, body) : -1;
    if (b < 0 || b >= n_ || atom->map(atom->tag[i]) != i) continue;
    visit(i, xcm_[b]);
  }
}

void BodyView::map_centres_affinely(const double lo[2], const double len[2],
                                    const double len_new[2]) const {
  if (rigid_) {
    // Every rank maps all bodies the same way, so the copies stay identical.
    double** centres = rigid_->centres();
    for (int k = 0; k < rigid_->n_bodies(); ++k)
      for (int d = 0; d < 2; ++d)
        centres[k][d] = affine_map(centres[k][d], lo[d], len[d], lo[d], len_new[d]);
    return;
  }
  if (!ms_) return;
  // Velocities, orientations and image flags are left alone: fix multisphere
  // regenerates the atoms from xcm at the next step.
  for (int b = 0; b < n_; ++b)
    for (int d = 0; d < 2; ++d)
      xcm_[b][d] = affine_map(xcm_[b][d], lo[d], len[d], lo[d], len_new[d]);
}

void require_after_integrator(LAMMPS* lmp, const Fix* fix, const char* caller) {
  const Fix* integrator = BodyView(lmp, caller).integrator_fix();
  int me = -1, it = -1;
  for (int f = 0; f < lmp->modify->nfix; ++f) {
    if (lmp->modify->fix[f] == fix) me = f;
    if (lmp->modify->fix[f] == integrator) it = f;
  }
  if (me < it)
    lmp->error->all(FLERR, fmt::format("{} must be defined after fix {} ({})", caller,
                                       integrator->id, integrator->style).c_str());
}

std::vector<BodyState> local_bodies(LAMMPS* lmp, const char* caller) {
  const BodyView view(lmp, caller);
  const Domain* domain = lmp->domain;
  std::vector<BodyState> out;
  for (int b = 0; b < view.n(); ++b) {
    if (!view.owns(b)) continue;
    BodyState& s = out.emplace_back();
    s.id = view.id(b);
    // A plain sphere is wrapped into the box only when atoms are re-neighboured.
    s.xcm = {domain->boxlo[0] + wrap_periodic(view.centre(b)[0] - domain->boxlo[0], domain->xprd),
             domain->boxlo[1] + wrap_periodic(view.centre(b)[1] - domain->boxlo[1], domain->yprd)};
    s.angle = view.angle(b);
    s.mass = view.mass(b);
    s.inertia_z = view.inertia_z(b);
    s.vcm = {view.velocity(b)[0], view.velocity(b)[1]};
    s.omega_z = view.omega_z(b);
  }
  return out;
}

BodyTable::BodyTable(std::vector<BodyState> sorted_by_id) : bodies_(std::move(sorted_by_id)) {
  std::int64_t max_id = 0;
  for (const BodyState& b : bodies_) max_id = std::max(max_id, b.id);
  index_of_id_.assign(max_id + 1, -1);
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].id >= 0) index_of_id_[bodies_[i].id] = static_cast<int>(i);
}

const BodyState* BodyTable::find(std::int64_t id) const {
  if (id < 0 || id >= static_cast<std::int64_t>(index_of_id_.size())) return nullptr;
  const int i = index_of_id_[id];
  return i < 0 ? nullptr : &bodies_[i];
}

BodyTable all_bodies(LAMMPS* lmp, const char* caller) {
  constexpr int kFields = 9;
  const std::vector<BodyState> mine = local_bodies(lmp, caller);
  std::vector<double> send;
  send.reserve(mine.size() * kFields);
  for (const BodyState& b : mine)
    send.insert(send.end(), {static_cast<double>(b.id), b.xcm.x(), b.xcm.y(), b.angle,
                             b.mass, b.inertia_z, b.vcm.x(), b.vcm.y(), b.omega_z});
  const std::vector<double> recv = allgather_doubles(send, lmp->world);
  std::vector<BodyState> all(recv.size() / kFields);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const double* r = &recv[i * kFields];
    all[i].id = static_cast<std::int64_t>(r[0]);
    all[i].xcm = {r[1], r[2]};
    all[i].angle = r[3];
    all[i].mass = r[4];
    all[i].inertia_z = r[5];
    all[i].vcm = {r[6], r[7]};
    all[i].omega_z = r[8];
  }
  std::sort(all.begin(), all.end(),
            [](const BodyState& a, const BodyState& b) { return a.id < b.id; });
  return BodyTable(std::move(all));
}

}  // namespace fdem
