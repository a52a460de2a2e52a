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

  // Whether a fix fdem/restart writes a file at the end of this step.
  static bool writes_now(LAMMPS* lmp);
  // On a step whose end a restart file records: re-neighbours the atoms now, as the setup
  // of the run resumed from that file will (pbc, exchange, sort, ghosts, neighbour lists),
  // once per step. Fix fdem/biaxial calls it right after its box move, so that the rest of
  // the step's outputs already see the state the resumed run starts from.
  static void reneighbour_as_a_resumed_run_will(LAMMPS* lmp);
  // Puts the body forces and torques of the file back (once, after the run's setup has
  // recomputed them): fix fdem/restart's own setup does it, fix fdem/biaxial's setup calls
  // it earlier, so that the first row of the outputs sees them too.
  static void restore_forces_now(LAMMPS* lmp);

 private:
  void restore_forces();
  void write_with_atoms_in_the_box(const std::string& file);
  std::string pattern_;  // file name, '*' replaced by the step
  // Body forces and torques of the step a restart file was written at, as read back:
  // id, fx, fy, torque z per body.
  std::vector<double> restored_;
  bigint restored_step_ = -1;
  bigint reneighboured_step_ = -1;
};

}  // namespace LAMMPS_NS

#endif
#endif
