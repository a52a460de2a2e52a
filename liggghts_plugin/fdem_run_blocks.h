// fdem/run_blocks N max M until NAME [steady VAR RATE] log FILE: runs blocks of N steps
// (`run N post no`) until the equal-style variable NAME is non-zero after a block (and,
// with steady, VAR changed by less than RATE per unit time over it), at most M blocks, with
// LIGGGHTS's output of the blocks in FILE and one line per block in the main log
// (docs/fdem_run_blocks.md).
#ifdef COMMAND_CLASS

CommandStyle(fdem/run_blocks, FdemRunBlocks)

#else

#ifndef FDEM_RUN_BLOCKS_H
#define FDEM_RUN_BLOCKS_H

#include "pointers.h"

#include <string>

namespace LAMMPS_NS {

class FdemRunBlocks : protected Pointers {
 public:
  explicit FdemRunBlocks(LAMMPS* lmp) : Pointers(lmp) {}
  void command(int narg, char** arg);

 private:
  // On rank 0, to the main log's screen and log file.
  void say(const std::string& line);
};

}  // namespace LAMMPS_NS

#endif
#endif
