#include "liggghts_plugin/fdem_neighbor.h"

#include "atom.h"
#include "error.h"
#include "fix_contact_history.h"
#include "lammps.h"
#include "my_page.h"
#include "neigh_list.h"

#include <algorithm>

namespace LAMMPS_NS {

namespace {
// LIGGGHTS's own words for a list page too small, so that the advice is the same.
constexpr const char* kOverflow = "Neighbor list overflow, boost neigh_modify one";
}  // namespace

FdemNeighbor::FdemNeighbor(LAMMPS* lmp) : Neighbor(lmp) {}

// LIGGGHTS picks granular_bin_no_newton for the granular lists it builds itself (not for
// copies or skip lists of them): those are built by the project's function instead, which
// falls back on LIGGGHTS's at each build where it does not apply.
void FdemNeighbor::choose_build(int index, NeighRequest* rq) {
  Neighbor::choose_build(index, rq);
  if (pair_build[index] == &FdemNeighbor::granular_bin_no_newton)
    pair_build[index] = static_cast<PairPtr>(&FdemNeighbor::granular_rows_no_newton);
}

bool FdemNeighbor::builds_in_rows() const {
  return !stock_ && !includegroup && !triclinic && exclusions_fit_one_key();
}

bool FdemNeighbor::exclusions_fit_one_key() const {
  if (!exclude) return true;
  return nex_type == 0 && nex_group == 0 && nex_mol == 1 && atom->molecule != nullptr;
}

// Neighbor::exclusion for one molecule exclusion: a pair is excluded when both atoms are
// in the group, both have a molecule id (> −1) and the ids are equal. An atom outside
// that gets a key no other atom has.
void FdemNeighbor::fill_exclusion_keys(int nall) {
  key_.resize(nall);
  const bool by_molecule = exclude && nex_mol == 1;
  const int bit = by_molecule ? ex_mol_bit[0] : 0;
  const int *mask = atom->mask, *molecule = atom->molecule;
  for (int i = 0; i < nall; ++i)
    key_[i] = by_molecule && (mask[i] & bit) && molecule[i] > -1 ? molecule[i] : -1 - i;
}

// The lists of Neighbor::granular_bin_no_newton (neigh_gran.cpp), pair by pair and in its
// order, with its contact-history hand-over: for a pair that overlaps, the history stored
// with the partner of that tag (FixContactHistory), else zeros.
void FdemNeighbor::granular_rows_no_newton(NeighList* list) {
  if (!builds_in_rows()) {
    granular_bin_no_newton(list);
    return;
  }
  double** x = atom->x;
  const double* radius = atom->radius;
  const int* tag = atom->tag;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;

  bin_of_.resize(nall);
  for (int i = 0; i < nall; ++i) bin_of_[i] = coord2bin(x[i]);
  fill_exclusion_keys(nall);
  fdem::sort_into_bin_rows(nall, mbins, bin_of_.data(), nall > 0 ? x[0] : nullptr, radius,
                           key_.data(), rows_);
  neighbours_.resize(static_cast<std::size_t>(nall) + fdem::kRunTestSlack);
  touching_.resize(static_cast<std::size_t>(nall) + fdem::kRunTestSlack);
  const fdem::PairReach reach{skin, contactDistanceFactor};

  int* ilist = list->ilist;
  int* numneigh = list->numneigh;
  int** firstneigh = list->firstneigh;
  MyPage<int>* ipage = list->ipage;
  FixContactHistory* history = list->fix_history;
  NeighList* hlist = history ? list->listgranhistory : nullptr;
  const int dnum = hlist ? hlist->dnum : 0;

  ipage->reset();
  if (hlist) {
    hlist->ipage->reset();
    hlist->dpage->reset();
  }
  int inum = 0;
  for (int i = 0; i < nlocal; ++i) {
    const int n = fdem::near_atoms_above(rows_, i, x[i], radius[i], key_[i], bin_of_[i], list->stencil,
                                         list->nstencil, reach, neighbours_.data(), touching_.data());
    if (n > list->oneatom) error->one(FLERR, kOverflow);
    int* neighptr = ipage->vget();
    std::copy(neighbours_.begin(), neighbours_.begin() + n, neighptr);
    if (hlist) {
      int* flag = hlist->ipage->vget();
      double* hist = hlist->dpage->vget();
      if (!flag || !hist) error->one(FLERR, kOverflow);
      const int npartner = history->n_partner(i);
      for (int m = 0; m < n; ++m) {
        int p = npartner;
        if (touching_[m]) {
          const int tag_j = tag[neighbours_[m]];
          for (p = 0; p < npartner; ++p)
            if (history->partner(i, p) == tag_j) break;
        }
        flag[m] = p < npartner;
        double* h = &hist[static_cast<std::size_t>(m) * dnum];
        if (p < npartner) std::copy_n(history->contacthistory(i, p), dnum, h);
        else std::fill_n(h, dnum, 0.0);
      }
      hlist->firstneigh[i] = flag;
      hlist->firstdouble[i] = hist;
      hlist->ipage->vgot(n);
      hlist->dpage->vgot(n * dnum);
    }
    ilist[inum++] = i;
    firstneigh[i] = neighptr;
    numneigh[i] = n;
    ipage->vgot(n);
    if (ipage->status()) error->one(FLERR, kOverflow);
  }
  list->inum = inum;
}

}  // namespace LAMMPS_NS

namespace fdem {

void use_fdem_neighbor(LAMMPS_NS::LAMMPS* lmp) {
  delete lmp->neighbor;
  lmp->neighbor = new LAMMPS_NS::FdemNeighbor(lmp);
}

}  // namespace fdem
