// fix fdem/rotation: accumulated (unwrapped) rotation of every multisphere body since the
// fix was defined — the start of shear (core/rotation_tracking.h,
// docs/fix_fdem_rotation.md). compute fdem/micro and fix fdem/dump read it.
#ifdef FIX_CLASS

FixStyle(fdem/rotation, FixFdemRotation)

#else

#ifndef FDEM_FIX_FDEM_ROTATION_H
#define FDEM_FIX_FDEM_ROTATION_H

#include "fix.h"

#include "core/rotation_tracking.h"

namespace LAMMPS_NS {

class FixFdemRotation : public Fix {
 public:
  FixFdemRotation(LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void setup(int) override;
  void end_of_step() override;
  // The reference orientations and accumulated rotations are restart data: a resumed
  // shear continues the rotations since the start of the shear.
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;
  // Brings the accumulated rotations up to the current step (at most once per step, so
  // the order in which fixes and computes call it does not matter). Collective.
  void update_now();
  const fdem::RotationTracker& tracker() const { return tracker_; }

 private:
  fdem::RotationTracker tracker_;
  bigint last_update_ = -1;
};

// The fix fdem/rotation with this id; error->all naming `caller` if there is none.
FixFdemRotation& find_fix_fdem_rotation(LAMMPS* lmp, const char* id, const char* caller);

}  // namespace LAMMPS_NS

#endif
#endif
