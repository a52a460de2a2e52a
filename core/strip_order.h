#pragma once
// A memory order for records of points in the plane that follows LIGGGHTS's spatial sort
// of the atoms (fix fdem/rigid2d's body table, docs/fix_fdem_rigid2d.md "Memory order").
//
// LIGGGHTS sorts the atoms by bins in rows along x, the rows in order of y, so a pass over
// the atoms sweeps the sample strip by strip. A table that pass reads per atom (a clump's
// body) in another order is read at random: once the table outgrows the cache, nearly
// every read waits on memory. In strips of the same height, ordered by y and along x
// within a strip, the records a sweep reads lie close together in the table too.
#include <Eigen/Core>

#include <vector>

namespace fdem {

// The indices 0..n-1 of `points` ordered by strip floor((y − y_lo) / strip), then by x,
// then by index (a total order: the same on every rank for the same points). `strip` > 0.
std::vector<int> strip_order(const std::vector<Eigen::Vector2d>& points, double y_lo,
                             double strip);

}  // namespace fdem
