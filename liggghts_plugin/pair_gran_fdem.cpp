#include "liggghts_plugin/pair_gran_fdem.h"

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

#include <cmath>
#include <cstdio>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
constexpr const char* kStyle = "pair_style gran (liggghts_fdem)";
constexpr const char* kModel[] = {"model", "hooke/stiffness", "tangential", "history"};
// The flags the normal and the tangential model set on a touching pair
// (CONTACT_NORMAL_MODEL | CONTACT_TANGENTIAL_MODEL of LIGGGHTS's contact_model_constants.h,
// which the packaged headers cannot include): fix contacthistory keeps the history of a
// flagged pair across neighbour-list builds.
constexpr int kTouchFlags = (1 << 0) | (1 << 2);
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

// The packaged loop's arithmetic for two touching spheres (default surface model,
// hooke/stiffness normal model with damping proportional to the effective mass,
// tangential history model with tangential damping), in its order of operations, so that
// every force, torque and history value has the same bits. Pairs that do not touch are
// skipped, as there: their history is left as it is until the next neighbour-list build.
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

  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    const double xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2], radi = radius[i];
    int* const flags = first_flag[i];
    double* const hist_i = first_hist[i];
    const int* const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      const double* const xj = x + 3 * j;
      const double delx = xi - xj[0], dely = yi - xj[1], delz = zi - xj[2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radj = radius[j], radsum = radi + radj;
      if (!(rsq < radsum * radsum)) continue;

      const double r = std::sqrt(rsq), rinv = 1.0 / r;
      const double enx = delx * rinv, eny = dely * rinv, enz = delz * rinv;
      const double mi = rmass[i], mj = rmass[j];
      double meff = mi * mj / (mi + mj);
      if (mask[i] & freeze) meff = mj;
      if (mask[j] & freeze) meff = mi;
      const int itype = type[i], jtype = type[j];

      // Relative velocity at the contact: normal part, tangential part with the spheres'
      // rotation at the contact radii (default surface model).
      const double *vi = v + 3 * i, *vj = v + 3 * j, *wi = omega + 3 * i, *wj = omega + 3 * j;
      const double vr1 = vi[0] - vj[0], vr2 = vi[1] - vj[1], vr3 = vi[2] - vj[2];
      const double vn = vr1 * enx + vr2 * eny + vr3 * enz;
      const double vt1 = vr1 - vn * enx, vt2 = vr2 - vn * eny, vt3 = vr3 - vn * enz;
      const double deltan = radsum - r;
      const double cri = radi - 0.5 * deltan, crj = radj - 0.5 * deltan;
      const double wr1 = (cri * wi[0] + crj * wj[0]) * rinv;
      const double wr2 = (cri * wi[1] + crj * wj[1]) * rinv;
      const double wr3 = (cri * wi[2] + crj * wj[2]) * rinv;
      const double vtr1 = vt1 - (delz * wr2 - dely * wr3);
      const double vtr2 = vt2 - (delx * wr3 - delz * wr1);
      const double vtr3 = vt3 - (dely * wr1 - delx * wr2);

      // Normal force: spring on the overlap, dashpot on the normal velocity.
      flags[jj] |= kTouchFlags;
      const double kn = at(kn_, itype, jtype), kt = at(kt_, itype, jtype);
      const double gamman = meff * at(gamman_, itype, jtype);
      const double gammat = meff * at(gammat_, itype, jtype);
      const double fn = -gamman * vn + kn * deltan;
      double fi[3] = {0.0, 0.0, 0.0}, fj[3] = {0.0, 0.0, 0.0};
      fi[0] += fn * enx;
      fi[1] += fn * eny;
      fi[2] += fn * enz;
      fj[0] += -fi[0];
      fj[1] += -fi[1];
      fj[2] += -fi[2];

      // Tangential force: the history spring, projected on the contact plane, limited by
      // Coulomb friction (the spring then shortened to the limit), else with its dashpot.
      double* const shear = &hist_i[dnum * jj];
      if (update_history) {
        shear[0] += vtr1 * dt;
        shear[1] += vtr2 * dt;
        shear[2] += vtr3 * dt;
        const double rsht = shear[0] * enx + shear[1] * eny + shear[2] * enz;
        shear[0] -= rsht * enx;
        shear[1] -= rsht * eny;
        shear[2] -= rsht * enz;
      }
      const double shrmag =
          std::sqrt(shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2]);
      double ft1 = -(kt * shear[0]), ft2 = -(kt * shear[1]), ft3 = -(kt * shear[2]);
      const double ft_shear = kt * shrmag;
      const double ft_friction = at(mu_, itype, jtype) * std::fabs(fn);
      if (ft_shear > ft_friction) {
        if (shrmag != 0.0) {
          const double ratio = ft_friction / ft_shear;
          ft1 *= ratio;
          ft2 *= ratio;
          ft3 *= ratio;
          if (update_history) {
            shear[0] = -ft1 / kt;
            shear[1] = -ft2 / kt;
            shear[2] = -ft3 / kt;
          }
        } else {
          ft1 = ft2 = ft3 = 0.0;
        }
      } else {
        ft1 -= gammat * vtr1;
        ft2 -= gammat * vtr2;
        ft3 -= gammat * vtr3;
      }
      const double tor1 = eny * ft3 - enz * ft2;
      const double tor2 = enz * ft1 - enx * ft3;
      const double tor3 = enx * ft2 - eny * ft1;
      const double ti[3] = {0.0 + -cri * tor1, 0.0 + -cri * tor2, 0.0 + -cri * tor3};
      const double tj[3] = {0.0 + -crj * tor1, 0.0 + -crj * tor2, 0.0 + -crj * tor3};
      fi[0] += ft1;
      fi[1] += ft2;
      fi[2] += ft3;
      fj[0] += -ft1;
      fj[1] += -ft2;
      fj[2] += -ft3;

      if (apply) {
        const double relax_i = relax(i);
        for (int c = 0; c < 3; ++c) {
          f[3 * i + c] += relax_i * fi[c];
          torque[3 * i + c] += relax_i * ti[c];
        }
        if (newton || j < nlocal) {
          const double relax_j = relax(j);
          for (int c = 0; c < 3; ++c) {
            f[3 * j + c] += relax_j * fj[c];
            torque[3 * j + c] += relax_j * tj[c];
          }
        }
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton, 0.0, 0.0, fi[0], fi[1], fi[2], delx, dely, delz);
    }
  }
}
