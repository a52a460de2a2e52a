// fdem/check_settings: refuses, before the first step, any setting of the biaxial job
// outside its range, and any -var of the command line that the input script does not
// define, or that is given twice (liggghts_plugin/run_settings.h,
// docs/fdem_check_settings.md).
#ifdef COMMAND_CLASS

CommandStyle(fdem/check_settings, FdemCheckSettings)

#else

#ifndef FDEM_CHECK_SETTINGS_H
#define FDEM_CHECK_SETTINGS_H

#include "pointers.h"

namespace LAMMPS_NS {

class FdemCheckSettings : protected Pointers {
 public:
  explicit FdemCheckSettings(LAMMPS* lmp) : Pointers(lmp) {}
  void command(int narg, char** arg);
};

}  // namespace LAMMPS_NS

#endif
#endif
