// fdem/integrator: decides which integrator moves the grains (grain_integrators.h: plain
// spheres as discs, planar rigid bodies, multisphere clumps), and tells the input scripts
// through the string variable fdem_integrator (docs/fdem_integrator.md). A LAMMPS command.
#ifdef COMMAND_CLASS

CommandStyle(fdem/integrator, FdemIntegrator)

#else

#ifndef FDEM_INTEGRATOR_H
#define FDEM_INTEGRATOR_H

#include "pointers.h"

namespace fdem {
struct Packing;
struct PackingGrain;
// The first grain of the packing with more than one circle, or nullptr (a disc packing,
// which plain spheres can run).
const PackingGrain* first_clump(const Packing& pk);
}  // namespace fdem

namespace LAMMPS_NS {

class FdemIntegrator : protected Pointers {
 public:
  // The variable the command sets: the chosen integrator's name ("discs", "rigid2d", ...).
  static constexpr const char* kVariable = "fdem_integrator";

  explicit FdemIntegrator(LAMMPS* lmp) : Pointers(lmp) {}
  void command(int narg, char** arg);
};

}  // namespace LAMMPS_NS

#endif
#endif
