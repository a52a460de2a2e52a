#include "liggghts_plugin/fix_fdem_quasistatic.h"

#include "liggghts_plugin/compute_fdem_stress.h"

#include "compute.h"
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
constexpr const char* kStyle = "fix fdem/quasistatic";
}

// fix ID group fdem/quasistatic N stress CID max_inertial I
//   N      steps between checks (> 0)
//   CID    a compute fdem/stress (it gives the inertial number I = ε̇ d sqrt(ρ/p))
//   I      largest inertial number allowed (> 0)
FixFdemQuasistatic::FixFdemQuasistatic(LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg) {
  if (narg != 8 || std::strcmp(arg[4], "stress") != 0 || std::strcmp(arg[6], "max_inertial") != 0)
    error->all(FLERR, fmt::format("Illegal {} command: expected 'fix ID group fdem/quasistatic "
                                  "N stress CID max_inertial I'", kStyle).c_str());
  nevery = force->inumeric(FLERR, arg[3]);
  stress_id_ = arg[5];
  max_inertial_ = force->numeric(FLERR, arg[7]);
  if (nevery <= 0 || !(max_inertial_ > 0.0))
    error->all(FLERR, fmt::format("Illegal {} command: N = {} must be > 0 and max_inertial = {} "
                                  "> 0", kStyle, nevery, max_inertial_).c_str());
}

int FixFdemQuasistatic::setmask() { return END_OF_STEP; }

void FixFdemQuasistatic::init() {
  stress_ = modify->find_compute_id(stress_id_.c_str());
  if (!stress_ || std::strcmp(stress_->style, "fdem/stress") != 0)
    error->all(FLERR, fmt::format("{}: '{}' is not a compute fdem/stress", kStyle,
                                  stress_id_).c_str());
}

// A sample sheared too fast is a dense flow, not a quasi-static test: its q/p and
// dilatancy depend on the rate, and the paper's comparison no longer holds. The check
// reads the compute when the CSV output also does (same step: no second evaluation).
void FixFdemQuasistatic::end_of_step() {
  if (stress_->invoked_vector != update->ntimestep) {
    modify->clearstep_compute();
    stress_->compute_vector();
    modify->addstep_compute(update->ntimestep + nevery);
  }
  const double inertial = stress_->vector[ComputeFdemStress::INERTIAL - 1];
  const double p = stress_->vector[ComputeFdemStress::P - 1];
  if (!std::isfinite(inertial) || !std::isfinite(p))
    error->all(FLERR, fmt::format("{}: the stress is not finite at step {} (p = {}): the "
                                  "integration has diverged", kStyle, update->ntimestep,
                                  p).c_str());
  if (inertial > max_inertial_)
    error->all(FLERR, fmt::format("{}: the shear is not quasi-static at step {}: inertial "
                                  "number I = {:.3g} > max_inertial = {:.3g} (p = {:.4g} Pa); "
                                  "lower strain_rate (I is proportional to it)", kStyle,
                                  update->ntimestep, inertial, max_inertial_, p).c_str());
}
