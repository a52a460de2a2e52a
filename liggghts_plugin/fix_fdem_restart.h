// fix fdem/restart: periodic restart files that are complete when they appear under
// their name and from which a run resumes exactly (docs/fix_fdem_restart.md).
#ifdef FIX_CLASS

FixStyle(fdem/restart, FixFdemRestart)

#else

#ifndef FDEM_FIX_FDEM_RESTART_H
#define FDEM_FIX_FDEM_RESTART_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixFdemRestart : public Fix {
 public:
  FixFdemRestart(LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void setup(int vflag) override;
  void end_of_step() override;
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

 private:
  void write_with_atoms_in_the_box(const std::string& file);
  std::string pattern_;  // file name, '*' replaced by the step
  // Body forces and torques of the step a restart file was written at, as read back:
  // id, fx, fy, torque z per body.
  std::vector<double> restored_;
  bigint restored_step_ = -1;
};

}  // namespace LAMMPS_NS

#endif
#endif
