#include "liggghts_plugin/fix_fdem_rotation.h"
#include "liggghts_plugin/style_timer.h"

#include "liggghts_plugin/body_access.h"

#include "error.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include <fmt/format.h>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/rotation";
}

// fix ID group fdem/rotation N
FixFdemRotation::FixFdemRotation(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 4)
    error->all(FLERR, fmt::format("Illegal {} command: expected 'fix ID group {} N'", kStyle,
                                  "fdem/rotation").c_str());
  nevery = force->inumeric(FLERR, arg[3]);
  if (nevery < 1)
    error->all(FLERR, fmt::format("Illegal {} command: N = {} must be >= 1", kStyle, arg[3])
                          .c_str());
}

int FixFdemRotation::setmask() { return END_OF_STEP; }

void FixFdemRotation::setup(int) { update_now(); }

void FixFdemRotation::end_of_step() {
  const fdem::ScopedStyleTime timer(kStyle);
  update_now();
}

void FixFdemRotation::update_now() {
  if (last_update_ == update->ntimestep) return;
  last_update_ = update->ntimestep;
  const fdem::BodyTable table = fdem::all_bodies(lmp, kStyle);
  std::vector<std::int64_t> ids;
  std::vector<double> angles;
  ids.reserve(table.bodies().size());
  angles.reserve(table.bodies().size());
  for (const fdem::BodyState& b : table.bodies()) {
    ids.push_back(b.id);
    angles.push_back(b.angle);
  }
  tracker_.update(ids, angles);
}

FixFdemRotation& LAMMPS_NS::find_fix_fdem_rotation(LAMMPS* lmp, const char* id,
                                                   const char* caller) {
  const int i = lmp->modify->find_fix(id);
  auto* fix = i < 0 ? nullptr : dynamic_cast<FixFdemRotation*>(lmp->modify->fix[i]);
  if (!fix)
    lmp->error->all(FLERR, fmt::format("{}: '{}' is not the id of a fix fdem/rotation", caller,
                                       id).c_str());
  return *fix;
}
