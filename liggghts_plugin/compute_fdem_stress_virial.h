// compute fdem/stress/virial: the normal stresses σxx, σyy of the Love–Weber stress with
// body-centroid branch vectors (as compute fdem/stress), from the pair style's own virial
// and a per-body correction, cheap enough for the servo of every few steps
// (docs/compute_fdem_stress_virial.md).
#ifdef COMPUTE_CLASS

ComputeStyle(fdem/stress/virial, ComputeFdemStressVirial)

#else

#ifndef FDEM_COMPUTE_FDEM_STRESS_VIRIAL_H
#define FDEM_COMPUTE_FDEM_STRESS_VIRIAL_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeFdemStressVirial : public Compute {
 public:
  // Vector entries (1-based): the first two are those of compute fdem/stress.
  enum Entry { SXX = 1, SYY, P, NENTRIES = P };

  ComputeFdemStressVirial(LAMMPS* lmp, int& iarg, int narg, char** arg);
  ~ComputeFdemStressVirial() override;
  void init() override;
  void compute_vector() override;

 private:
  double thickness_ = 0.0;  // m, the packing's unless given (fix fdem/packing)
};

}  // namespace LAMMPS_NS

#endif
#endif
