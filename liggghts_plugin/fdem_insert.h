// fdem/insert: creates one body per grain of a packing folder written by `fourier_gen
// pack`: a multisphere clump, or a plain sphere for fix fdem/nve/disc
// (docs/fdem_insert.md). A LAMMPS command, like create_atoms.
#ifdef COMMAND_CLASS

CommandStyle(fdem/insert, FdemInsert)

#else

#ifndef FDEM_INSERT_H
#define FDEM_INSERT_H

#include "pointers.h"

namespace LAMMPS_NS {

class FdemInsert : protected Pointers {
 public:
  explicit FdemInsert(LAMMPS* lmp) : Pointers(lmp) {}
  void command(int narg, char** arg);
};

}  // namespace LAMMPS_NS

#endif
#endif
