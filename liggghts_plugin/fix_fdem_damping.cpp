#include "liggghts_plugin/fix_fdem_damping.h"
#include "liggghts_plugin/style_timer.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/liggghts_internals.h"

#include "error.h"
#include "fix_multisphere.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/damping";

double damping_force(double alpha, double f, double v) {
  return v > 0.0 ? -alpha * std::fabs(f) : (v < 0.0 ? alpha * std::fabs(f) : 0.0);
}

double parse_alpha(LAMMPS* lmp, char* s) {
  const double a = lmp->force->numeric(FLERR, s);
  if (!(a >= 0.0 && a < 1.0))
    lmp->error->all(FLERR, fmt::format("Illegal {} command: alpha = {} must be in [0, 1)",
                                       kStyle, a).c_str());
  return a;
}
}  // namespace

// fix ID group fdem/damping alpha A
FixFdemDamping::FixFdemDamping(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 5 || std::strcmp(arg[3], "alpha") != 0)
    error->all(FLERR, fmt::format("Illegal {} command: expected 'fix ID group fdem/damping "
                                  "alpha A'", kStyle).c_str());
  alpha_ = parse_alpha(lmp, arg[4]);
}

int FixFdemDamping::setmask() { return FINAL_INTEGRATE; }

// fix_modify ID alpha A: change the damping between runs without redefining the fix.
int FixFdemDamping::modify_param(int narg, char** arg) {
  if (narg >= 2 && std::strcmp(arg[0], "alpha") == 0) {
    alpha_ = parse_alpha(lmp, arg[1]);
    return 2;
  }
  return 0;
}

void FixFdemDamping::init() {
  // fix multisphere sums the atom forces into the body force and integrates in the same
  // final_integrate(); this fix corrects that half-kick afterwards, so it must come later.
  fdem::require_after_fix_multisphere(lmp, this, kStyle);
}

// Velocity Verlet gives half of each force to this step's closing half-kick (just done by
// fix multisphere) and half to the next step's opening half-kick (from the stored body
// force). Adding the damping force to both is the same as damping the force itself.
void FixFdemDamping::final_integrate() {
  const fdem::ScopedStyleTime timer(kStyle);
  if (alpha_ == 0.0) return;
  FixMultisphere& fms = fdem::find_fix_multisphere(lmp, kStyle);
  const fdem::internals::BodyArrays a = fdem::internals::body_arrays(lmp, fms);
  double **fcm = a.fcm, **torquecm = a.torque, **vcm = a.vcm, **omega = a.omega,
         **angmom = a.angmom, **inertia = a.inertia;
  const double dtf = 0.5 * update->dt * force->ftm2v;
  for (int b = 0; b < a.n; ++b) {
    const double m = fdem::internals::body_mass(fms, b);
    for (int d = 0; d < 2; ++d) {
      const double fd = damping_force(alpha_, fcm[b][d], vcm[b][d]);
      vcm[b][d] += dtf * fd / m;
      fcm[b][d] += fd;
    }
    // The body z axis is the world z axis (fdem/insert), so ω_z = L_z / I_z.
    const double td = damping_force(alpha_, torquecm[b][2], omega[b][2]);
    angmom[b][2] += dtf * td;
    torquecm[b][2] += td;
    omega[b][2] = angmom[b][2] / inertia[b][2];
  }
}
