// compute fdem/dtcrit: critical time step of the multisphere clumps from their mass,
// rotational inertia and the summed stiffness of their current contacts
// (liggghts_plugin/critical_timestep.h, docs/compute_fdem_dtcrit.md). Warns when the
// run's time step exceeds it.
#ifdef COMPUTE_CLASS

ComputeStyle(fdem/dtcrit, ComputeFdemDtcrit)

#else

#ifndef FDEM_COMPUTE_FDEM_DTCRIT_H
#define FDEM_COMPUTE_FDEM_DTCRIT_H

#include "compute.h"

#include <memory>

namespace fdem { class ContactGather; }

namespace LAMMPS_NS {

class ComputeFdemDtcrit : public Compute {
 public:
  ComputeFdemDtcrit(LAMMPS* lmp, int& iarg, int narg, char** arg);
  ~ComputeFdemDtcrit() override;
  void init() override {}
  double compute_scalar() override;

 private:
  std::unique_ptr<fdem::ContactGather> gather_;
  double kn_ = 0.0;
  int min_contacts_ = 4;
};

}  // namespace LAMMPS_NS

#endif
#endif
