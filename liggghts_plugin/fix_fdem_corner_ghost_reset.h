// fix fdem/corner_ghost_reset: works around a LIGGGHTS 3.8.0 fix multisphere bug that
// loses a body on more than one MPI rank (docs/fix_fdem_corner_ghost_reset.md).
#ifdef FIX_CLASS

FixStyle(fdem/corner_ghost_reset, FixFdemCornerGhostReset)

#else

#ifndef FDEM_FIX_FDEM_CORNER_GHOST_RESET_H
#define FDEM_FIX_FDEM_CORNER_GHOST_RESET_H

#include "fix.h"

namespace LAMMPS_NS {

class FixFdemCornerGhostReset : public Fix {
 public:
  FixFdemCornerGhostReset(LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;

 private:
  class FixPropertyAtom* corner_ghost_ = nullptr;
};

}  // namespace LAMMPS_NS

#endif
#endif
