// compute fdem/micro: contact statistics, fabric, force anisotropy, stress–force–fabric,
// blocking moment and rotation mobility of the sample as one global vector, in the
// column order of core/micromechanics.h (docs/compute_fdem_micro.md).
#ifdef COMPUTE_CLASS

ComputeStyle(fdem/micro, ComputeFdemMicro)

#else

#ifndef FDEM_COMPUTE_FDEM_MICRO_H
#define FDEM_COMPUTE_FDEM_MICRO_H

#include "compute.h"

#include <memory>
#include <string>

namespace fdem { class ContactGather; }

namespace LAMMPS_NS {

class ComputeFdemMicro : public Compute {
 public:
  ComputeFdemMicro(LAMMPS* lmp, int& iarg, int narg, char** arg);
  ~ComputeFdemMicro() override;
  void init() override;
  void compute_vector() override;

 private:
  std::unique_ptr<fdem::ContactGather> gather_;
  std::string rotation_id_;
  double thickness_ = 0.0;
};

}  // namespace LAMMPS_NS

#endif
#endif
