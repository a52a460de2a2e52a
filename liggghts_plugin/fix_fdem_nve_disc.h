// fix fdem/nve/disc: velocity-Verlet integration of plain spheres as the discs of a
// D3 = 0 packing, in the plane: x, y from the force and rmass, ω_z from the torque and
// the packing's polar moment of inertia, and the orientation θ accumulated from ω_z
// (docs/fix_fdem_nve_disc.md). The integrator of the sphere path, where fix multisphere
// would spend most of a disc step on one-sphere bodies.
#ifdef FIX_CLASS

FixStyle(fdem/nve/disc, FixFdemNveDisc)

#else

#ifndef FDEM_FIX_FDEM_NVE_DISC_H
#define FDEM_FIX_FDEM_NVE_DISC_H

#include "fix.h"

namespace LAMMPS_NS {

class FixPropertyAtom;

class FixFdemNveDisc : public Fix {
 public:
  // The fix property/atom holding every sphere's polar inertia (kg·m², column 0) and
  // orientation (rad, column 1), which the input script defines before this fix:
  //   fix ID all property/atom fdemDisc vector yes no no 0 0
  static constexpr const char* kProperty = "fdemDisc";

  FixFdemNveDisc(LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void initial_integrate(int) override;
  void final_integrate() override;

  // Per-atom columns of the property (local atoms): fdem/insert fills them, the body view
  // (body_access.h) reads them.
  double& inertia(int i) { return values()[i][0]; }
  double& angle(int i) { return values()[i][1]; }
  LAMMPS_NS::Fix& property();

 private:
  void half_kick();  // v and ω_z by ½ dt of the force and torque
  double** values() { return property().array_atom; }
  FixPropertyAtom* property_ = nullptr;
  double dtv_ = 0.0, dtf_ = 0.0;
};

}  // namespace LAMMPS_NS

#endif
#endif
