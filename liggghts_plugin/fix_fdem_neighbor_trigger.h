// fix fdem/neighbor_trigger: rebuilds the neighbour lists of a homogeneously deforming
// periodic cell when an atom's own (non-affine) motion requires it, not its share of the
// cell's deformation (docs/fix_fdem_neighbor_trigger.md).
#ifdef FIX_CLASS

FixStyle(fdem/neighbor_trigger, FixFdemNeighborTrigger)

#else

#ifndef FDEM_FIX_FDEM_NEIGHBOR_TRIGGER_H
#define FDEM_FIX_FDEM_NEIGHBOR_TRIGGER_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixFdemNeighborTrigger : public Fix {
 public:
  FixFdemNeighborTrigger(LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void post_run() override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
  void post_integrate() override;

 private:
  // Positions and box of the last build, in the local atom order of that build (atoms
  // change rank or order only when the lists are rebuilt).
  std::vector<double> x_build_;
  double lo_build_[3] = {0, 0, 0}, len_build_[3] = {1, 1, 1};
  // `stencil planar`: each build's stencils are cut to the atoms' z layer when they have
  // one (pre_neighbor); the last build's were.
  bool planar_stencil_ = true;
  bool stencils_cut_ = false;
  std::string announced_;  // the log's last line on how the builds walk the bins
  // LAMMPS's own rebuild settings (neigh_modify), set aside from the first init() of a
  // run to its end (post_run). Not in the destructor: at the end of the process, or at
  // `clear`, LIGGGHTS deletes Neighbor before the fixes.
  bool overriding_ = false;
  int every_ = 1, delay_ = 0, dist_check_ = 1;
};

}  // namespace LAMMPS_NS

#endif
#endif
