#include "liggghts_plugin/fix_fdem_damping.h"
#include "liggghts_plugin/style_timer.h"

#include "liggghts_plugin/body_access.h"

#include "core/local_damping.h"

#include "error.h"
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
  // The integrator (fix multisphere, fix fdem/nve/disc) makes its closing half kick in
  // final_integrate(); this fix corrects that half kick afterwards, so it must come later.
  fdem::require_after_integrator(lmp, this, kStyle);
}

// Velocity Verlet gives half of each force to this step's closing half-kick (just done by
// the integrator) and half to the next step's opening half-kick (from the stored body
// force). Adding the damping force to both is the same as damping the force itself.
void FixFdemDamping::final_integrate() {
  const fdem::ScopedStyleTime timer(kStyle);
  if (alpha_ == 0.0) return;
  const fdem::BodyView view(lmp, kStyle);
  fdem::GrainBodies& bodies = *view;
  const double dtf = 0.5 * update->dt * force->ftm2v;
  if (fdem::PlanarBody* records = bodies.planar_records()) {
    for (int b = 0; b < bodies.n(); ++b) fdem::add_local_damping(records[b], alpha_, dtf);
    return;
  }
  for (int b = 0; b < bodies.n(); ++b) {
    const Eigen::Vector2d f = bodies.net_force(b), v = bodies.velocity(b);
    bodies.add_after_final_kick(b, {fdem::local_damping_force(alpha_, f[0], v[0]),
                                    fdem::local_damping_force(alpha_, f[1], v[1])},
                                fdem::local_damping_force(alpha_, bodies.torque_z(b),
                                                          bodies.omega_z(b)),
                                dtf);
  }
}
