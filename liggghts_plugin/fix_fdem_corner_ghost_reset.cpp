#include "liggghts_plugin/fix_fdem_corner_ghost_reset.h"
#include "liggghts_plugin/style_timer.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/liggghts_internals.h"

#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "modify.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/corner_ghost_reset";
}  // namespace

// Why this fix exists. Fix multisphere moves sphere positions to their owners by a reverse
// communication from ghost copies: a ghost sends its x if its rank owns the body, or if
// its per-atom flag "cornerghost" is set, which marks a ghost that relayed body data from
// a ghost of a ghost (a periodic image at a corner of the sub-domain). The flag is cleared
// at the start of FixMultisphere::pre_neighbor(), set again by the image communication
// there, and only then are the bodies exchanged between ranks. A ghost whose body has just
// moved to another rank therefore keeps the flag although its rank no longer updates its
// position: at the next step it overwrites the owner's sphere with its stale position,
// shifted by a box length when the ghost is a periodic image. The body's image flags no
// longer match, the sphere lands one box length away at the next re-neighbouring, and
// fix multisphere drops the body whose sphere it cannot find (measured on the study's
// d3_0.02 case, docs/known_issues.md).
//
// Clearing the flags right after fix multisphere's pre_neighbor() is exact: every reverse
// communication sets them again where a relay is needed, since it unpacks the swaps in
// reverse order, so a ghost of a ghost always delivers before its relay packs.
FixFdemCornerGhostReset::FixFdemCornerGhostReset(LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg) {
  if (narg != 3)
    error->all(FLERR, fmt::format("Illegal {} command: expected 'fix ID all "
                                  "fdem/corner_ghost_reset' (no arguments)", kStyle).c_str());
}

int FixFdemCornerGhostReset::setmask() { return PRE_NEIGHBOR; }

void FixFdemCornerGhostReset::init() {
  if (std::strcmp(fdem::BodyView(lmp, kStyle)->fix().style, "multisphere") != 0)
    error->all(FLERR, fmt::format("{} works around a fix multisphere bug: plain spheres (fix "
                                  "fdem/nve/disc) do not need it, remove it", kStyle).c_str());
  fdem::require_after_integrator(lmp, this, kStyle);
  corner_ghost_ = fdem::internals::corner_ghost_flags(lmp);
  if (!corner_ghost_)
    error->all(FLERR, fmt::format("{}: fix multisphere's per-atom fix 'cornerghost' is missing "
                                  "(not LIGGGHTS 3.8.0?)", kStyle).c_str());
}

void FixFdemCornerGhostReset::setup_pre_neighbor() { pre_neighbor(); }

void FixFdemCornerGhostReset::pre_neighbor() {
  const fdem::ScopedStyleTime timer(kStyle);
  double* flag = corner_ghost_->vector_atom;
  std::fill(flag, flag + atom->nlocal + atom->nghost, 0.0);
}
