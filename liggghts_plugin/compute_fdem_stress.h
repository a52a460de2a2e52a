// compute fdem/stress: Love–Weber stress of the periodic cell with body-centroid branch
// vectors (core/love_weber_stress.h), compression positive, per unit thickness
// (docs/compute_fdem_stress.md).
#ifdef COMPUTE_CLASS

ComputeStyle(fdem/stress, ComputeFdemStress)

#else

#ifndef FDEM_COMPUTE_FDEM_STRESS_H
#define FDEM_COMPUTE_FDEM_STRESS_H

#include "compute.h"

#include <memory>

namespace fdem { class ContactGather; }

namespace LAMMPS_NS {

class ComputeFdemStress : public Compute {
 public:
  // Vector entries (1-based, as c_ID[i] in scripts).
  enum Entry { SXX = 1, SYY, SXY, P, Q, Q_OVER_P, INERTIAL, EPS_A, EPS_V, NCONTACTS,
               UNBALANCED, NENTRIES = UNBALANCED };

  ComputeFdemStress(LAMMPS* lmp, int& iarg, int narg, char** arg);
  ~ComputeFdemStress() override;
  void init() override;
  void compute_vector() override;

 private:
  std::unique_ptr<fdem::ContactGather> gather_;
  double thickness_ = 0.0;  // m, the packing's unless given (fix fdem/packing)
  double density_ = 0.0;    // kg/m³, likewise
  double erate_ = 0.0;
  double lx0_ = 0.0, ly0_ = 0.0;
  double mean_diameter_ = 0.0;
};

}  // namespace LAMMPS_NS

#endif
#endif
