#include "liggghts_plugin/compute_fdem_micro.h"
#include "liggghts_plugin/style_timer.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/call_core.h"
#include "liggghts_plugin/contact_gather.h"
#include "liggghts_plugin/fix_fdem_packing.h"
#include "liggghts_plugin/micro_style_args.h"
#include "liggghts_plugin/fix_fdem_rotation.h"

#include "core/micromechanics.h"

#include "domain.h"
#include "error.h"
#include "force.h"
#include "update.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
constexpr const char* kStyle = "compute fdem/micro";
}

// compute ID group fdem/micro rotation FIX_ID [thickness T]  (default: the packing's)
ComputeFdemMicro::ComputeFdemMicro(LAMMPS* lmp, int& iarg, int narg, char** arg)
    : Compute(lmp, iarg, narg, arg), gather_(new fdem::ContactGather(lmp, kStyle)) {
  const fdem::MicroStyleArgs args =
      fdem::parse_micro_style_args(error, force, kStyle, iarg, narg, arg);
  rotation_id_ = args.rotation_id;
  thickness_ = fdem::sample_thickness(lmp, kStyle, args.thickness);
  iarg = narg;  // LIGGGHTS computes report how far they parsed through iarg
  vector_flag = 1;
  size_vector = static_cast<int>(fdem::micromechanics_columns().size());
  extvector = 0;
  vector = new double[size_vector]();
}

ComputeFdemMicro::~ComputeFdemMicro() { delete[] vector; }

void ComputeFdemMicro::init() { find_fix_fdem_rotation(lmp, rotation_id_.c_str(), kStyle); }

void ComputeFdemMicro::compute_vector() {
  const fdem::ScopedStyleTime timer(kStyle);
  invoked_vector = update->ntimestep;
  FixFdemRotation& rotation = find_fix_fdem_rotation(lmp, rotation_id_.c_str(), kStyle);
  rotation.update_now();
  const fdem::ContactList contacts = gather_->all_contacts();
  const fdem::BodyTable bodies = fdem::all_bodies(lmp, kStyle);
  std::vector<fdem::BodyRotation> rotations;
  rotations.reserve(bodies.bodies().size());
  for (const fdem::BodyState& b : bodies.bodies())
    rotations.push_back({b.id, rotation.tracker().accumulated(b.id)});
  // Every rank has every contact and body.
  const fdem::Micromechanics m =
      fdem::call_core(lmp, FLERR, fdem::FailingRanks::kAll, kStyle, [&] {
        return fdem::compute_micromechanics(contacts, rotations, domain->xprd * domain->yprd,
                                            thickness_);
      });
  const std::vector<double> values = fdem::micromechanics_values(m);
  std::copy(values.begin(), values.end(), vector);
}
