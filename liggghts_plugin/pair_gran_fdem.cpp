#include "liggghts_plugin/pair_gran_fdem.h"

#include "liggghts_plugin/liggghts_internals.h"

#include "core/hooke_history_contact.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_global.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

namespace {
constexpr const char* kStyle = "pair_style gran (liggghts_fdem)";
constexpr const char* kModel[] = {"model", "hooke/stiffness", "tangential", "history"};
// How many spheres ahead the lean loop asks for the pages of a sphere's pairs.
constexpr int kListsAhead = 4;
}  // namespace

PairGranFdem::PairGranFdem(LAMMPS* lmp) : PairGranProxy(lmp) {}

// The lean loop implements one model with its default options: any other keyword changes
// the arithmetic, and the packaged loop runs.
void PairGranFdem::settings(int narg, char** arg) {
  lean_model_ = narg == 4;
  for (int k = 0; lean_model_ && k < 4; ++k) lean_model_ = std::strcmp(arg[k], kModel[k]) == 0;
  PairGranProxy::settings(narg, arg);
}

// pair_modify fdem_loop packaged|lean [other pair_modify keywords]
void PairGranFdem::modify_params(int narg, char** arg) {
  if (narg >= 1 && std::strcmp(arg[0], "fdem_loop") == 0) {
    if (narg < 2 || (std::strcmp(arg[1], "packaged") != 0 && std::strcmp(arg[1], "lean") != 0))
      error->all(FLERR, "Illegal pair_modify command: fdem_loop needs 'packaged' or 'lean'");
    packaged_chosen_ = std::strcmp(arg[1], "packaged") == 0;
    if (narg > 2) Pair::modify_params(narg - 2, arg + 2);
    return;
  }
  Pair::modify_params(narg, arg);
}

void PairGranFdem::init_style() {
  PairGranProxy::init_style();
  // Fixes are only added between runs.
  insert_stream_ = modify->n_fixes_style("insert/stream/predefined") > 0;
  const std::string loop = lean_loop_applies() ? "lean" : "packaged";
  if (comm->me == 0 && loop != announced_loop_) {
    const std::string line = fmt::format("fdem: pair gran force loop {}\n", loop);
    if (screen) std::fputs(line.c_str(), screen);
    if (logfile) std::fputs(line.c_str(), logfile);
  }
  announced_loop_ = loop;
  if (!lean_model_) return;
  ntypes_ = atom->ntypes;
  const auto read = [&](const char* name, std::vector<double>& m) {
    auto* p = static_cast<FixPropertyGlobal*>(modify->find_fix_property(
        name, "property/global", "peratomtypepair", ntypes_, ntypes_, kStyle));
    m.assign(static_cast<std::size_t>(ntypes_ + 1) * (ntypes_ + 1), 0.0);
    for (int i = 1; i <= ntypes_; ++i)
      for (int j = 1; j <= ntypes_; ++j)
        m[static_cast<std::size_t>(i) * (ntypes_ + 1) + j] = p->compute_array(i - 1, j - 1);
  };
  read("kn", kn_);
  read("kt", kt_);
  // The packaged model divides k_n and k_t by the pressure unit's factor for every pair:
  // the same quotient, taken once.
  for (std::vector<double>* k : {&kn_, &kt_})
    for (double& value : *k) value /= force->nktv2p;
  read("gamman", gamman_);
  read("gammat", gammat_);
  read("coefficientFriction", mu_);
  // The tangential model's history is the first the style registers (shear x, y, z).
  if (history_arg.empty() || history_arg[0].name != "shearx")
    error->all(FLERR, fmt::format("{}: the contact history does not start with the "
                                  "tangential displacement (shearx)", kStyle).c_str());
}

bool PairGranFdem::lean_loop_applies() const {
  return lean_model_ && !packaged_chosen_ && !storeContactForces() &&
         !store_contact_forces_stress_ && !store_multicontact_data_ &&
         !store_sum_normal_force() && !fr_pair() && atom->rmass_flag &&
         !atom->superquadric_flag && !atom->shapetype_flag &&
         neighbor->contactDistanceFactor == 1.0 && !force->cg_active() &&
         !insert_stream_;
}

void PairGranFdem::compute_force(int eflag, int vflag, int addflag) {
  // compute_pgl (addflag) reports each contact to a compute pair/gran/local: packaged.
  if (addflag || !listgranhistory || !lean_loop_applies())
    PairGranProxy::compute_force(eflag, vflag, addflag);
  else
    lean_force_loop(eflag, vflag);
}

// LIGGGHTS keeps the spheres sorted by rows of bins (atom_modify sort), so a sphere's
// neighbours of higher index lie at most a few rows of bins further on in the arrays:
// the lead (at 8000 grains in flow, half the pairs 590 spheres or more ahead, 99.9 %
// within 1250). A sphere's data is first read as the neighbour of a sphere about one lead
// before it, at a place no hardware prefetcher foresees, and in a sample larger than the
// cache it then comes from memory. The loop asks for the data of the spheres one lead
// ahead instead, in order, so that it has arrived when it is first read. The lead is the
// 99.9th percentile of j − i over the local pairs of every 16th sphere, plus a sixteenth:
// the largest is no measure, since a sphere wrapped across a periodic side keeps its index
// far from its new neighbours until the next sort. (Ghosts lie after the local spheres,
// out of that order: not counted.)
void PairGranFdem::measure_lead() {
  const int nlocal = atom->nlocal;
  leads_.clear();
  for (int ii = 0; ii < list->inum; ii += 16) {
    const int i = list->ilist[ii];
    const int* const jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      if (j < nlocal) leads_.push_back(j - i);
    }
  }
  lead_ = 0;
  if (!leads_.empty()) {
    const auto at = leads_.begin() + static_cast<std::ptrdiff_t>(leads_.size() * 999 / 1000);
    std::nth_element(leads_.begin(), at, leads_.end());
    const int percentile = std::max(0, *at);
    lead_ = percentile + percentile / 16;
  }
  lead_build_ = neighbor->lastcall;
}

// Per touching pair: gather it from LIGGGHTS's arrays, apply the contact law
// (core/hooke_history_contact.h, the packaged loop's arithmetic in its order of
// operations), scatter the forces and torques, so that every force, torque and history
// value has the packaged loop's bits. Pairs that do not touch are skipped, as there: their
// history is left as it is until the next neighbour-list build.
void PairGranFdem::lean_force_loop(int eflag, int vflag) {
  if (eflag || vflag) ev_setup(eflag, vflag);
  else evflag = vflag_fdotr = 0;
  if (list->inum == 0) return;  // a rank without atoms may have no per-atom arrays yet

  // Per-atom arrays of 3 are contiguous rows (memory->create): one load per value instead
  // of a row pointer and the value.
  const double* const x = atom->x[0];
  const double* const v = atom->v[0];
  const double* const omega = atom->omega[0];
  double* const f = atom->f[0];
  double* const torque = atom->torque[0];
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal, newton = force->newton_pair;
  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int** firstneigh = list->firstneigh;
  int** first_flag = listgranhistory->firstneigh;
  double** first_hist = listgranhistory->firstdouble;
  const int dnum = this->dnum();
  const int freeze = freeze_group_bit();
  const bool apply = computeflag();
  const bool update_history = computeflag() && shearupdate();
  const double dt = update->dt;
  // With one atom type (every sample of the project) and no freeze group, a touching pair
  // needs neither sphere's type nor mask: the loads of the neighbour's, one array each
  // that waits on memory in a large sample, are skipped; the values are the same.
  const bool one_type = ntypes_ == 1;
  const fdem::HookeHistoryCoefficients coeff_one_type =
      one_type ? coefficients(1, 1) : fdem::HookeHistoryCoefficients{};

  if (neighbor->lastcall != lead_build_) measure_lead();
  const int lead = lead_;

  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    const double xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2], radi = radius[i];
    int* const flags = first_flag[i];
    double* const hist_i = first_hist[i];
    const int* const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    // The contact history, touch flags and neighbour list of the sphere kListsAhead on,
    // requested now: a sphere's pairs are few and sparse in those pages, too short a
    // stream for the hardware prefetcher, and their loads would otherwise wait on memory
    // once the sample no longer fits the cache. One sphere takes some 30 ns here, a load
    // from memory over 100 ns: 4 spheres ahead took the 8000-grain step in flow to 0.97x
    // the time of 1 ahead with the history alone (docs/pair_gran_fdem.md).
    if (ii + kListsAhead < inum) {
      const int ahead = ilist[ii + kListsAhead];
      const double* const hist = first_hist[ahead];
      __builtin_prefetch(hist, 1);
      __builtin_prefetch(hist + 8, 1);
      __builtin_prefetch(first_flag[ahead], 1);
      __builtin_prefetch(firstneigh[ahead]);
    }
    // The data of the spheres one lead ahead (measure_lead), every 8 spheres: the line of
    // their radii and masses, and the three lines of each of their rows of three.
    if (const int a = i + lead; lead > 0 && (ii & 7) == 0 && a + 8 <= nlocal) {
      __builtin_prefetch(radius + a);
      __builtin_prefetch(rmass + a);
      for (int line = 0; line < 24; line += 8) {
        __builtin_prefetch(x + 3 * a + line);
        __builtin_prefetch(v + 3 * a + line);
        __builtin_prefetch(omega + 3 * a + line);
        __builtin_prefetch(f + 3 * a + line, 1);
        __builtin_prefetch(torque + 3 * a + line, 1);
      }
    }
    // First pass: the touching neighbours, without a branch. Most listed pairs are skin
    // pairs, and which of them touch is unpredictable: a branch per pair mispredicts
    // often. The touching ones keep their list order.
    if (touching_.size() < static_cast<std::size_t>(jnum)) touching_.resize(jnum);
    int* const touching = touching_.data();
    int ntouch = 0;
    for (int jj = 0; jj < jnum; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      const double* const xj = x + 3 * j;
      const double dx = xi - xj[0], dy = yi - xj[1], dz = zi - xj[2];
      touching[ntouch] = jj;
      ntouch += fdem::spheres_touch(dx * dx + dy * dy + dz * dz, radi + radius[j]);
    }
    for (int t = 0; t < ntouch; ++t) {
      const int jj = touching[t];
      const int j = jlist[jj] & NEIGHMASK;
      const double* const xj = x + 3 * j;
      const double del[3] = {xi - xj[0], yi - xj[1], zi - xj[2]};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      const double radj = radius[j];

      const double mi = rmass[i], mj = rmass[j];
      double meff = mi * mj / (mi + mj);
      if (freeze) {
        if (mask[i] & freeze) meff = mj;
        if (mask[j] & freeze) meff = mi;
      }
      const fdem::HookeHistoryCoefficients coeff =
          one_type ? coeff_one_type : coefficients(type[i], type[j]);
      flags[jj] |= fdem::internals::kTouchingPairFlags;
      const fdem::HookeHistoryForces c = fdem::hooke_history_contact(
          {del, rsq, radi, radj, v + 3 * i, v + 3 * j, omega + 3 * i, omega + 3 * j, meff},
          coeff, dt, update_history, &hist_i[dnum * jj]);

      if (apply) {
        const double relax_i = relax(i);
        for (int k = 0; k < 3; ++k) {
          f[3 * i + k] += relax_i * c.fi[k];
          torque[3 * i + k] += relax_i * c.ti[k];
        }
        if (newton || j < nlocal) {
          const double relax_j = relax(j);
          for (int k = 0; k < 3; ++k) {
            f[3 * j + k] += relax_j * c.fj[k];
            torque[3 * j + k] += relax_j * c.tj[k];
          }
        }
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton, 0.0, 0.0, c.fi[0], c.fi[1], c.fi[2], del[0], del[1],
                     del[2]);
    }
  }
}
