// fdem/check_restart FILE: refuses, before read_restart, a restart file that is not the
// one its run completed (missing, empty, truncated, changed bytes), naming the file and
// what is wrong; on as many ranks as the run that wrote it, sets that run's processor
// grid. fdem/seal_restart FILE: writes the seal of a restart file that the write_restart
// command wrote (fix fdem/restart seals its own). docs/fix_fdem_restart.md, "Integrity";
// liggghts_plugin/restart_seal.h.
#ifdef COMMAND_CLASS

CommandStyle(fdem/check_restart, FdemCheckRestart)
CommandStyle(fdem/seal_restart, FdemSealRestart)

#else

#ifndef FDEM_RESTART_FILE_H
#define FDEM_RESTART_FILE_H

#include "pointers.h"

#include <string>

namespace LAMMPS_NS {

class FdemCheckRestart : protected Pointers {
 public:
  explicit FdemCheckRestart(LAMMPS* lmp) : Pointers(lmp) {}
  void command(int narg, char** arg);
};

class FdemSealRestart : protected Pointers {
 public:
  explicit FdemSealRestart(LAMMPS* lmp) : Pointers(lmp) {}
  void command(int narg, char** arg);
};

}  // namespace LAMMPS_NS

namespace fdem {
// Writes FILE.sum for the restart file FILE on rank 0 (the run's ranks and processor
// grid recorded); error->one naming the file if it cannot. Collective only in that every
// rank may call it: ranks other than 0 do nothing.
void seal_restart_file(LAMMPS_NS::LAMMPS* lmp, const std::string& file, const char* caller);
}  // namespace fdem

#endif
#endif
