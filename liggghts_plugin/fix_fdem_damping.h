// fix fdem/damping: global non-viscous (Cundall local) damping of every body (multisphere
// clump or plain sphere, body_access.h), F_d = −α |F| sign(v) per component and
// T_d,z = −α |T_z| sign(ω_z) (docs/fix_fdem_damping.md).
#ifdef FIX_CLASS

FixStyle(fdem/damping, FixFdemDamping)

#else

#ifndef FDEM_FIX_FDEM_DAMPING_H
#define FDEM_FIX_FDEM_DAMPING_H

#include "fix.h"

namespace LAMMPS_NS {

class FixFdemDamping : public Fix {
 public:
  FixFdemDamping(LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void final_integrate() override;
  int modify_param(int narg, char** arg) override;

 private:
  double alpha_ = 0.0;
};

}  // namespace LAMMPS_NS

#endif
#endif
