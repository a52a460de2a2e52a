#include "liggghts_plugin/fix_fdem_rotation.h"
#include "liggghts_plugin/style_timer.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/call_core.h"

#include "comm.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include <fmt/format.h>

#include <map>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/rotation";
// Restart data: layout tag, step of the last update, number of bodies, then id, last
// wrapped angle, accumulated rotation per body.
constexpr double kRestartLayout = 2.0e9 + 301;  // "fdem/rotation restart, layout 1"
constexpr int kPerBody = 3;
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
  restart_global = 1;
}

// Every rank holds the whole tracker (update_now gathers all bodies): rank 0 writes it.
void FixFdemRotation::write_restart(FILE* fp) {
  if (comm->me != 0) return;
  const auto& last = tracker_.last_angle_by_id();
  const auto& acc = tracker_.accumulated_by_id();
  std::vector<double> data = {kRestartLayout, static_cast<double>(last_update_),
                              static_cast<double>(last.size())};
  for (const auto& [body, angle] : last) {
    const auto it = acc.find(body);
    data.insert(data.end(), {static_cast<double>(body), angle, it == acc.end() ? 0.0 : it->second});
  }
  const int size = static_cast<int>(data.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(data.data(), sizeof(double), data.size(), fp);
}

void FixFdemRotation::restart(char* buf) {
  const double* d = reinterpret_cast<const double*>(buf);
  if (d[0] != kRestartLayout || !(d[2] >= 0))
    error->all(FLERR, fmt::format("{} {}: the restart file holds fix data of another layout "
                                  "(written by another version of the plugin)", kStyle,
                                  id).c_str());
  std::map<std::int64_t, double> last, acc;
  const auto n = static_cast<std::size_t>(d[2]);
  for (std::size_t k = 0; k < n; ++k) {
    const double* b = d + 3 + kPerBody * k;
    const auto body = static_cast<std::int64_t>(b[0]);
    last[body] = b[1];
    acc[body] = b[2];
  }
  tracker_.restore(std::move(last), std::move(acc));
  // The tracker holds the rotations up to this step: the setup's update is then a no-op.
  last_update_ = static_cast<bigint>(d[1]);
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
  // Every rank has every body.
  fdem::call_core(lmp, FLERR, fdem::FailingRanks::kAll, kStyle,
                  [&] { tracker_.update(ids, angles); });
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
