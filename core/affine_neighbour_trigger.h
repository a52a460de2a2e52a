#pragma once
// When the neighbour lists of a homogeneously deforming periodic cell must be rebuilt
// (fix fdem/neighbor_trigger, docs/fix_fdem_neighbor_trigger.md).
//
// LAMMPS rebuilds when any atom has moved half the skin since the last build, minus the
// motion of the box corners. In a cell that deforms homogeneously about a fixed origin,
// an atom's displacement is mostly the affine one, ε·(x − lo), which grows with the
// atom's distance from the origin and so with the cell's size, although it barely
// changes which pairs are near: two atoms r apart move apart by only ε·r. Measured
// against the affine map of its position at the last build instead, an atom moves by
// its own (non-affine) motion alone.
//
// Why no contact is missed. Let s be the stretch of the cell since the last build (per
// axis, L_now / L_build), m = min(1, s_x, s_y, s_z), and w_i the displacement of atom i
// from the affine map of its build position. A pair not in the list at the build was at
// least R + skin apart (R = r_i + r_j, the contact distance); its periodic images map
// affinely too. Now it is at least m (R + skin) − |w_i| − |w_j| apart, which exceeds R
// as long as every |w| stays below
//     d = (skin − (1 − m)(R_max + skin)) / 2,      R_max + skin ≤ the largest neighbour cutoff,
// the trigger distance below (with m = 1, half the skin, as LAMMPS's own check).
#include <Eigen/Core>

namespace fdem {

// The displacement of a point from the affine image of its position at the last build:
// x_now − (lo_now + s ⊙ (x_build − lo_build)). Inline: the trigger evaluates it for every
// atom at every step.
inline Eigen::Vector3d non_affine_displacement(const Eigen::Vector3d& x_now, const Eigen::Vector3d& x_build,
                                               const Eigen::Vector3d& lo_now, const Eigen::Vector3d& lo_build,
                                               const Eigen::Vector3d& stretch) {
  return x_now - (lo_now + stretch.cwiseProduct(x_build - lo_build));
}

// The largest non-affine displacement no atom may exceed (may be ≤ 0: rebuild now), for
// a list of the given skin whose largest pair cutoff (contact distance + skin) is
// `cutoff_max`, after the cell has stretched by `stretch` since the build.
double affine_trigger_distance(double skin, double cutoff_max, const Eigen::Vector3d& stretch);

}  // namespace fdem
