#include "liggghts_plugin/compute_fdem_stress.h"
#include "liggghts_plugin/style_timer.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/call_core.h"
#include "liggghts_plugin/contact_gather.h"
#include "liggghts_plugin/fix_fdem_packing.h"

#include "core/cell_strain.h"
#include "core/love_weber_stress.h"

#include "domain.h"
#include "error.h"
#include "force.h"
#include "update.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <optional>

using namespace LAMMPS_NS;

namespace {
constexpr const char* kStyle = "compute fdem/stress";
}

// compute ID group fdem/stress [thickness T] [density RHO] [erate R] [ref LX0 LY0]
// thickness and density default to the packing's (fix fdem/packing, recorded by
// fdem/insert); a value given here must agree with it.
ComputeFdemStress::ComputeFdemStress(LAMMPS* lmp, int& iarg, int narg, char** arg)
    : Compute(lmp, iarg, narg, arg), gather_(new fdem::ContactGather(lmp, kStyle)) {
  bool have_ref = false;
  std::optional<double> thickness, density;
  for (; iarg < narg; ++iarg) {
    const auto need = [&](int n) {
      if (iarg + n >= narg)
        error->all(FLERR, fmt::format("Illegal {} command: '{}' needs {} value(s)", kStyle,
                                      arg[iarg], n).c_str());
    };
    if (!std::strcmp(arg[iarg], "thickness")) {
      need(1);
      thickness = force->numeric(FLERR, arg[++iarg]);
    } else if (!std::strcmp(arg[iarg], "density")) {
      need(1);
      density = force->numeric(FLERR, arg[++iarg]);
    } else if (!std::strcmp(arg[iarg], "erate")) {
      need(1);
      erate_ = force->numeric(FLERR, arg[++iarg]);
    } else if (!std::strcmp(arg[iarg], "ref")) {
      need(2);
      lx0_ = force->numeric(FLERR, arg[++iarg]);
      ly0_ = force->numeric(FLERR, arg[++iarg]);
      have_ref = true;
    } else {
      error->all(FLERR, fmt::format("Illegal {} command: unknown keyword '{}'", kStyle,
                                    arg[iarg]).c_str());
    }
  }
  thickness_ = fdem::sample_thickness(lmp, kStyle, thickness);
  // The density enters only the inertial number, which is 0 without a strain rate.
  const LAMMPS_NS::FixFdemPacking* record = fdem::find_packing_record(lmp);
  if (density || erate_ != 0.0 || (record && record->has_record()))
    density_ = fdem::sample_density(lmp, kStyle, density);
  if (!have_ref) {
    lx0_ = domain->xprd;
    ly0_ = domain->yprd;
  }
  if (!(lx0_ > 0.0) || !(ly0_ > 0.0))
    error->all(FLERR, fmt::format("Illegal {} command: reference sizes {} {} must be > 0",
                                  kStyle, lx0_, ly0_).c_str());
  vector_flag = 1;
  size_vector = NENTRIES;
  extvector = 0;
  vector = new double[NENTRIES];
  for (int k = 0; k < NENTRIES; ++k) vector[k] = 0.0;
}

ComputeFdemStress::~ComputeFdemStress() { delete[] vector; }

void ComputeFdemStress::init() {
  // Mean diameter of the discs with the grains' areas (area = m / (ρ t)).
  const fdem::BodyTable bodies = fdem::all_bodies(lmp, kStyle);
  double sum = 0.0;
  if (density_ > 0.0)
    for (const fdem::BodyState& b : bodies.bodies())
      sum += 2.0 * std::sqrt(b.mass / (density_ * thickness_ * M_PI));
  mean_diameter_ = bodies.bodies().empty() ? 0.0 : sum / bodies.bodies().size();
}

void ComputeFdemStress::compute_vector() {
  const fdem::ScopedStyleTime timer(kStyle);
  invoked_vector = update->ntimestep;
  // Every quantity here is a sum over contacts or bodies: reduce each rank's share with
  // one MPI_Allreduce instead of gathering the contacts (compute fdem/micro does that).
  const fdem::ContactList contacts = gather_->local_contacts();
  const double area = domain->xprd * domain->yprd;
  const Eigen::Matrix2d s_local = fdem::call_core(
      lmp, FLERR, fdem::FailingRanks::kAll, kStyle,
      [&] { return fdem::love_weber_stress(contacts, area, thickness_); });
  const fdem::BodyView view(lmp, kStyle);
  const fdem::GrainBodies& bodies = *view;
  // sxx, syx, sxy, syy, n_contacts, sum |f_contact|, sum |F_body|, n_bodies
  double local[8] = {s_local(0, 0), s_local(1, 0), s_local(0, 1), s_local(1, 1),
                     static_cast<double>(contacts.size()), 0.0, 0.0,
                     0.0};
  for (const fdem::Contact& c : contacts) local[5] += c.force.norm();
  for (int b = 0; b < bodies.n(); ++b) {
    if (!bodies.owns(b)) continue;
    const Eigen::Vector2d f = bodies.net_force(b);
    local[6] += std::hypot(f[0], f[1]);
    local[7] += 1.0;
  }
  double global[8];
  MPI_Allreduce(local, global, 8, MPI_DOUBLE, MPI_SUM, world);
  Eigen::Matrix2d s;
  s << global[0], global[2], global[1], global[3];
  const fdem::StressInvariants inv = fdem::stress_invariants(s);

  // Unbalanced-force ratio: mean |net force| on a body over mean |contact force|.
  const double n_contacts = global[4];
  const double mean_contact = n_contacts > 0 ? global[5] / n_contacts : 0.0;
  const double mean_net = global[7] > 0 ? global[6] / global[7] : 0.0;

  vector[SXX - 1] = s(0, 0);
  vector[SYY - 1] = s(1, 1);
  vector[SXY - 1] = 0.5 * (s(0, 1) + s(1, 0));
  vector[P - 1] = inv.p;
  vector[Q - 1] = inv.q;
  vector[Q_OVER_P - 1] = inv.p > 0.0 ? inv.q / inv.p : 0.0;
  vector[INERTIAL - 1] =
      inv.p > 0.0 ? std::fabs(erate_) * mean_diameter_ * std::sqrt(density_ / inv.p) : 0.0;
  const fdem::CellStrain strain = fdem::cell_strain(domain->xprd, domain->yprd, lx0_, ly0_);
  vector[EPS_A - 1] = strain.axial;
  vector[EPS_V - 1] = strain.volumetric;
  vector[NCONTACTS - 1] = n_contacts;
  vector[UNBALANCED - 1] = mean_contact > 0.0 ? mean_net / mean_contact : 0.0;
}
