#include "liggghts_plugin/multisphere_bodies.h"

#include "liggghts_plugin/box_servo.h"
#include "liggghts_plugin/grain_spheres.h"
#include "liggghts_plugin/sphere_body_centres.h"

#include "core/periodic.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_multisphere.h"
#include "lammps.h"
#include "modify.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fdem {

using namespace LAMMPS_NS;

MultisphereBodies::MultisphereBodies(LAMMPS* lmp, FixMultisphere& fms)
    : lmp_(lmp), fms_(fms), a_(internals::body_arrays(lmp, fms)) {}

std::unique_ptr<GrainBodies> MultisphereBodies::adapt(LAMMPS* lmp, Fix& fix) {
  return std::make_unique<MultisphereBodies>(lmp, static_cast<FixMultisphere&>(fix));
}

Fix& MultisphereBodies::fix() { return fms_; }

std::int64_t MultisphereBodies::n_all() const { return fms_.n_body_all(); }

std::int64_t MultisphereBodies::body_id(int b) const { return internals::body_tag(fms_, b); }

double MultisphereBodies::mass(int b) const { return internals::body_mass(fms_, b); }

double MultisphereBodies::angle(int b) const {
  return std::atan2(a_.ex_space[b][1], a_.ex_space[b][0]);
}

// Fix multisphere integrates the angular momentum; ω_z = L_z / I_z (z principal).
void MultisphereBodies::add_after_final_kick(int b, const Eigen::Vector2d& f, double tz,
                                             double dtf) {
  const double m = mass(b);
  a_.vcm[b][0] += dtf * f.x() / m;
  a_.vcm[b][1] += dtf * f.y() / m;
  a_.fcm[b][0] += f.x();
  a_.fcm[b][1] += f.y();
  a_.torque[b][2] += tz;
  a_.angmom[b][2] += dtf * tz;
  a_.omega[b][2] = a_.angmom[b][2] / a_.inertia[b][2];
}

void MultisphereBodies::set_force(int b, const Eigen::Vector2d& f, double tz) {
  a_.fcm[b][0] = f.x();
  a_.fcm[b][1] = f.y();
  a_.torque[b][2] = tz;
}

const int* MultisphereBodies::atom_body_ids() const { return internals::atom_body_tags(fms_); }

// Velocities, orientations and image flags are left alone: fix multisphere regenerates
// the atoms from xcm at the next step.
void MultisphereBodies::map_centres_affinely(const double lo[2], const double len[2],
                               const double len_new[2]) {
  for (int b = 0; b < a_.n; ++b)
    for (int d = 0; d < 2; ++d)
      a_.xcm[b][d] = affine_map(a_.xcm[b][d], lo[d], len[d], lo[d], len_new[d]);
}

int MultisphereBodies::local_body_of_atom(int i) const {
  const int tag = fms_.belongs_to(i);
  const int b = tag >= 0 ? internals::body_index(fms_, tag) : -1;
  return b < a_.n ? b : -1;
}

// The owner of a body holds every sphere of it as local atom or ghost; each sphere
// once, in its local atom or first ghost (Domain::is_owned_or_first_ghost), the copy
// fix multisphere sums.
void MultisphereBodies::visit_spheres_of_local_bodies(
    const std::function<void(int, const double*)>& visit) const {
  Atom* atom = lmp_->atom;
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; ++i) {
    const int b = local_body_of_atom(i);
    if (b < 0 || atom->map(atom->tag[i]) != i) continue;
    visit(i, a_.xcm[b]);
  }
}

// Only the rank that owns a body knows its centre; it labels every copy it holds of the
// body's spheres, and neighbour communication tells the others (SphereBodyCentres). That
// communication uses the buffers sized for the registered fixes, which is safe because
// fix multisphere communicates more values per atom.
bool MultisphereBodies::label_centres(int nall, std::vector<double>& centre,
                                      std::vector<char>& known, const char* caller) const {
  if (!internals::multisphere_comm_fits(fms_, SphereBodyCentres::kForward,
                                        SphereBodyCentres::kReverse))
    lmp_->error->all(FLERR, fmt::format("{}: fix multisphere communicates fewer values per "
                                        "atom than expected (not LIGGGHTS 3.8.0?)",
                                        caller).c_str());
  for (int i = 0; i < nall; ++i) {
    const int b = local_body_of_atom(i);
    if (b < 0) continue;
    centre[2 * i] = a_.xcm[b][0];
    centre[2 * i + 1] = a_.xcm[b][1];
    known[i] = 1;
  }
  return true;
}

// Long shears on several ranks lose bodies to a fix multisphere bug without it.
void MultisphereBodies::check_long_run(const char* caller) const {
  if (lmp_->comm->nprocs > 1 && lmp_->modify->n_fixes_style("fdem/corner_ghost_reset") == 0)
    lmp_->error->all(FLERR, fmt::format("{} on more than one MPI rank needs 'fix ID all "
                                        "fdem/corner_ghost_reset' after fix multisphere "
                                        "(docs/fix_fdem_corner_ghost_reset.md)",
                                        caller).c_str());
}

// One grain owned by this rank as a multisphere body: its spheres and its body (tag
// grain id + 1, set by end_insertion).
void MultisphereBodies::insert_grain(const PackingGrain& g,
                                     const std::vector<PackingCircle>& circles, bigint tag0,
                                     int type, double density) {
  const int first_local = lmp_->atom->nlocal;
  const std::vector<Vec2> d = create_grain_spheres(lmp_, g, circles, tag0, type, density);
  const double c = std::cos(g.theta), s = std::sin(g.theta);
  // Quasi-2D: translation in x, y and rotation about z only; z is a principal axis by
  // construction. The in-plane moments never act (tflag), they only need to be > 0.
  internals::MultisphereBody body;
  body.nspheres = static_cast<int>(circles.size());
  body.xcm[0] = g.x;
  body.xcm[1] = g.y;
  body.mass = g.mass;
  body.density = density;
  body.atom_type = type;
  body.inertia[0] = body.inertia[1] = 0.5 * g.inertia;
  body.inertia[2] = g.inertia;
  body.ex[0] = c;
  body.ex[1] = s;
  body.ey[0] = -s;
  body.ey[1] = c;
  body.ez[2] = 1.0;
  body.fflag[0] = body.fflag[1] = true;
  body.tflag[2] = true;
  std::vector<double> disp(3 * circles.size());
  std::vector<double*> disp_rows(circles.size());
  for (std::size_t k = 0; k < circles.size(); ++k) {
    disp[3 * k] = d[k].x();
    disp[3 * k + 1] = d[k].y();
    disp[3 * k + 2] = 0.0;
    disp_rows[k] = &disp[3 * k];
    body.r_bound = std::max(body.r_bound, d[k].norm() + circles[k].r);
  }
  body.displace = disp_rows.data();
  internals::add_multisphere_body(fms_, body);
  const int body_tag = g.id + 1;
  for (std::size_t k = 0; k < circles.size(); ++k)
    fms_.set_body_displace(first_local + static_cast<int>(k), disp_rows[k], body_tag, 1.0);
  inserted_tags_.push_back(body_tag);
}

// The body tags (the grain ids + 1, set before add_body_finalize so that it assigns
// none), and fix multisphere's per-atom body ids kept through the first setup.
void MultisphereBodies::end_insertion() {
  internals::set_last_body_tags(lmp_, fms_, inserted_tags_.data(),
                                static_cast<int>(inserted_tags_.size()));
  fms_.add_body_finalize();
  internals::keep_inserted_values(fms_);
}

}  // namespace fdem
