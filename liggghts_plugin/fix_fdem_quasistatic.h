// fix fdem/quasistatic: stops a shear whose inertial number leaves the quasi-static
// regime the results assume (docs/fix_fdem_quasistatic.md).
#ifdef FIX_CLASS

FixStyle(fdem/quasistatic, FixFdemQuasistatic)

#else

#ifndef FDEM_FIX_FDEM_QUASISTATIC_H
#define FDEM_FIX_FDEM_QUASISTATIC_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixFdemQuasistatic : public Fix {
 public:
  FixFdemQuasistatic(LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void end_of_step() override;

 private:
  std::string stress_id_;
  class Compute* stress_ = nullptr;
  double max_inertial_ = 0.0;
};

}  // namespace LAMMPS_NS

#endif
#endif
