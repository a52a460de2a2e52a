// FdemNeighbor: LIGGGHTS's Neighbor with the project's build of the granular half lists
// (newton off, the pair style's list with its contact history): the same lists to the
// bit, built from bins kept as contiguous rows (core/binned_pair_search.h) instead of
// LAMMPS's linked bins (docs/fix_fdem_neighbor_trigger.md, "The list build").
//
// Why a subclass: the build functions are Neighbor's protected members, picked per list
// by its virtual choose_build. The driver puts this class in place of the Neighbor that
// LAMMPS creates (fdem::use_fdem_neighbor), as LIGGGHTS's own CUDA package does with its
// NeighborCuda. After a `clear` LAMMPS makes a plain Neighbor again, which builds the
// same lists with LIGGGHTS's function.
#ifndef FDEM_FDEM_NEIGHBOR_H
#define FDEM_FDEM_NEIGHBOR_H

#include "neighbor.h"

#include "core/binned_pair_search.h"

#include <vector>

namespace LAMMPS_NS {

class FdemNeighbor : public Neighbor {
 public:
  explicit FdemNeighbor(LAMMPS* lmp);

  // Builds with LIGGGHTS's own function from now on (true), or with the project's (false,
  // the default). Read at every build.
  void use_liggghts_build(bool stock) { stock_ = stock; }
  // Whether the project's function builds the granular lists (it applies, and
  // use_liggghts_build(false)): no include group, an orthogonal box, at most one
  // molecule exclusion and no other.
  bool builds_in_rows() const;

 protected:
  void choose_build(int index, NeighRequest* rq) override;

 private:
  void granular_rows_no_newton(NeighList* list);
  // The only exclusion is one `neigh_modify exclude molecule` (or none), so that one key
  // per atom decides it; otherwise LIGGGHTS's function builds.
  bool exclusions_fit_one_key() const;
  void fill_exclusion_keys(int nall);

  bool stock_ = false;
  std::vector<int> bin_of_, key_, neighbours_;
  std::vector<unsigned char> touching_;
  fdem::BinRows rows_;
};

}  // namespace LAMMPS_NS

namespace fdem {
// Puts a FdemNeighbor in place of the Neighbor of a LAMMPS instance that has read no
// input yet (its settings are the defaults).
void use_fdem_neighbor(LAMMPS_NS::LAMMPS* lmp);
}  // namespace fdem

#endif
