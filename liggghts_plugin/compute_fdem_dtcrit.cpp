#include "liggghts_plugin/compute_fdem_dtcrit.h"
#include "liggghts_plugin/style_timer.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/call_core.h"
#include "liggghts_plugin/contact_gather.h"
#include "liggghts_plugin/critical_timestep.h"

#include "error.h"
#include "force.h"
#include "update.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <unordered_map>

using namespace LAMMPS_NS;

namespace {
constexpr const char* kStyle = "compute fdem/dtcrit";
}

// compute ID group fdem/dtcrit kn KN [min_contacts N]
ComputeFdemDtcrit::ComputeFdemDtcrit(LAMMPS* lmp, int& iarg, int narg, char** arg)
    : Compute(lmp, iarg, narg, arg), gather_(new fdem::ContactGather(lmp, kStyle)) {
  for (; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      error->all(FLERR, fmt::format("Illegal {} command: '{}' needs a value", kStyle,
                                    arg[iarg]).c_str());
    if (!std::strcmp(arg[iarg], "kn")) kn_ = force->numeric(FLERR, arg[iarg + 1]);
    else if (!std::strcmp(arg[iarg], "min_contacts"))
      min_contacts_ = force->inumeric(FLERR, arg[iarg + 1]);
    else
      error->all(FLERR, fmt::format("Illegal {} command: unknown keyword '{}'", kStyle,
                                    arg[iarg]).c_str());
  }
  if (!(kn_ > 0.0) || min_contacts_ < 0)
    error->all(FLERR, fmt::format("Illegal {} command: 'kn K' > 0 is required, min_contacts "
                                  ">= 0", kStyle).c_str());
  scalar_flag = 1;
  extscalar = 0;
}

ComputeFdemDtcrit::~ComputeFdemDtcrit() = default;

double ComputeFdemDtcrit::compute_scalar() {
  const fdem::ScopedStyleTime timer(kStyle);
  invoked_scalar = update->ntimestep;
  const fdem::BodyTable bodies = fdem::all_bodies(lmp, kStyle);
  const fdem::ContactList contacts = gather_->all_contacts();
  std::unordered_map<std::int64_t, fdem::ClumpContacts> clumps;
  for (const fdem::BodyState& b : bodies.bodies()) clumps[b.id] = {b.mass, b.inertia_z, {}};
  for (const fdem::Contact& c : contacts) {
    clumps[c.body_p].lever_arms.push_back(c.contact_point.norm());
    clumps[c.body_q].lever_arms.push_back((c.contact_point - c.branch).norm());
  }
  double dt = std::numeric_limits<double>::infinity();
  // Every rank has every body and contact: a body without mass or inertia fails on all.
  fdem::call_core(lmp, FLERR, fdem::FailingRanks::kAll, kStyle, [&] {
    for (const fdem::BodyState& b : bodies.bodies())
      dt = std::min(dt, fdem::clump_critical_timestep(clumps[b.id], kn_, min_contacts_));
  });
  scalar = dt;
  // Past the critical step the explicit integration of the stiffest clump mode amplifies
  // itself each step: the run would write numbers, not a result. The estimate changes as
  // contacts form, so it is checked whenever it is evaluated, not only at the start.
  if (update->dt > dt)
    error->all(FLERR, fmt::format("{}: time step {} s exceeds the critical step {} s of the "
                                  "clumps at step {}: the integration is unstable (lower dt, "
                                  "or dt_safety below 1)", kStyle, update->dt, dt,
                                  update->ntimestep).c_str());
  return scalar;
}
