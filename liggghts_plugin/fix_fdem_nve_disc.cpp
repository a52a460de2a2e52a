#include "liggghts_plugin/fix_fdem_nve_disc.h"

#include "liggghts_plugin/style_timer.h"

#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include <fmt/format.h>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/nve/disc";
}

// Why not fix nve/sphere: in a 3D box (which the insertion and the z walls need) it
// integrates ω with I = 0.4 m r², a solid sphere's, 20 % below a disc prism's 0.5 m r²,
// and keeps no orientation. This fix integrates the packing's polar inertia, and only
// the planar degrees of freedom: z, v_z, ω_x, ω_y are never written, so spheres created
// with z = 0 and zero out-of-plane motion stay exactly in the plane.
//
// fix ID group fdem/nve/disc
FixFdemNveDisc::FixFdemNveDisc(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 3)
    error->all(FLERR, fmt::format("Illegal {} command: expected 'fix ID group fdem/nve/disc' "
                                  "(no arguments)", kStyle).c_str());
  if (!atom->sphere_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, fmt::format("{} needs atom_style granular (radius, rmass, omega, "
                                  "torque)", kStyle).c_str());
  time_integrate = 1;
}

int FixFdemNveDisc::setmask() { return INITIAL_INTEGRATE | FINAL_INTEGRATE; }

Fix& FixFdemNveDisc::property() {
  if (!property_) {
    Fix* f = modify->find_fix_property(kProperty, "property/atom", "vector", 2, 0, kStyle, false);
    property_ = dynamic_cast<FixPropertyAtom*>(f);
    if (!property_)
      error->all(FLERR, fmt::format("{} needs 'fix ID all property/atom {} vector yes no no 0 "
                                    "0' defined before it (input_scripts/"
                                    "in.fdem_integrator_spheres)", kStyle, kProperty).c_str());
  }
  return *property_;
}

void FixFdemNveDisc::init() {
  property_ = nullptr;  // found again: the fix list may have changed between runs
  double** p = values();
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & groupbit) && !(p[i][0] > 0.0))
      error->one(FLERR, fmt::format("{}: atom {} has polar inertia {} (insert the packing "
                                    "with fdem/insert)", kStyle, atom->tag[i],
                                    p[i][0]).c_str());
  dtv_ = update->dt;
  dtf_ = 0.5 * update->dt * force->ftm2v;
}

// Velocity Verlet: the opening half kick, the drift of x, y and θ; the closing half kick.
void FixFdemNveDisc::initial_integrate(int) {
  const fdem::ScopedStyleTime timer(kStyle);
  half_kick();
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const int* mask = atom->mask;
  double** p = property_->array_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    x[i][0] += dtv_ * v[i][0];
    x[i][1] += dtv_ * v[i][1];
    p[i][1] += dtv_ * omega[i][2];
  }
}

void FixFdemNveDisc::final_integrate() {
  const fdem::ScopedStyleTime timer(kStyle);
  half_kick();
}

void FixFdemNveDisc::half_kick() {
  double **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double* rmass = atom->rmass;
  const int* mask = atom->mask;
  double** p = property_->array_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf_ / rmass[i];
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    omega[i][2] += dtf_ * torque[i][2] / p[i][0];
  }
}
