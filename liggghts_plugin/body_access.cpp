#include "liggghts_plugin/body_access.h"

#include "liggghts_plugin/allgather_doubles.h"
#include "liggghts_plugin/liggghts_internals.h"

#include "error.h"
#include "fix_multisphere.h"
#include "lammps.h"
#include "modify.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace fdem {

using namespace LAMMPS_NS;

FixMultisphere& find_fix_multisphere(LAMMPS* lmp, const char* caller) {
  if (lmp->modify->n_fixes_style("multisphere") != 1)
    lmp->error->all(FLERR, (std::string(caller) +
                            " requires exactly one fix multisphere").c_str());
  return *static_cast<FixMultisphere*>(lmp->modify->find_fix_style("multisphere", 0));
}

void require_after_fix_multisphere(LAMMPS* lmp, const Fix* fix, const char* caller) {
  const FixMultisphere& fms = find_fix_multisphere(lmp, caller);
  int me = -1, ms = -1;
  for (int f = 0; f < lmp->modify->nfix; ++f) {
    if (lmp->modify->fix[f] == fix) me = f;
    if (lmp->modify->fix[f] == &fms) ms = f;
  }
  if (me < ms)
    lmp->error->all(FLERR, (std::string(caller) + " must be defined after fix multisphere").c_str());
}

std::vector<BodyState> local_bodies(LAMMPS* lmp, const char* caller) {
  FixMultisphere& fms = find_fix_multisphere(lmp, caller);
  const internals::BodyArrays a = internals::body_arrays(lmp, fms);
  std::vector<BodyState> out(a.n);
  for (int b = 0; b < a.n; ++b) {
    BodyState& s = out[b];
    s.id = internals::body_tag(fms, b);
    s.xcm = {a.xcm[b][0], a.xcm[b][1]};
    s.angle = std::atan2(a.ex_space[b][1], a.ex_space[b][0]);
    s.mass = internals::body_mass(fms, b);
    // fdem/insert keeps the body z axis along the world z axis, so the third principal
    // moment is the one about z.
    s.inertia_z = a.inertia[b][2];
  }
  return out;
}

BodyTable::BodyTable(std::vector<BodyState> sorted_by_id) : bodies_(std::move(sorted_by_id)) {
  std::int64_t max_id = 0;
  for (const BodyState& b : bodies_) max_id = std::max(max_id, b.id);
  index_of_id_.assign(max_id + 1, -1);
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].id >= 0) index_of_id_[bodies_[i].id] = static_cast<int>(i);
}

const BodyState* BodyTable::find(std::int64_t id) const {
  if (id < 0 || id >= static_cast<std::int64_t>(index_of_id_.size())) return nullptr;
  const int i = index_of_id_[id];
  return i < 0 ? nullptr : &bodies_[i];
}

BodyTable all_bodies(LAMMPS* lmp, const char* caller) {
  constexpr int kFields = 6;
  const std::vector<BodyState> mine = local_bodies(lmp, caller);
  std::vector<double> send;
  send.reserve(mine.size() * kFields);
  for (const BodyState& b : mine)
    send.insert(send.end(), {static_cast<double>(b.id), b.xcm.x(), b.xcm.y(), b.angle,
                             b.mass, b.inertia_z});
  const std::vector<double> recv = allgather_doubles(send, lmp->world);
  std::vector<BodyState> all(recv.size() / kFields);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const double* r = &recv[i * kFields];
    all[i].id = static_cast<std::int64_t>(r[0]);
    all[i].xcm = {r[1], r[2]};
    all[i].angle = r[3];
    all[i].mass = r[4];
    all[i].inertia_z = r[5];
  }
  std::sort(all.begin(), all.end(),
            [](const BodyState& a, const BodyState& b) { return a.id < b.id; });
  return BodyTable(std::move(all));
}

}  // namespace fdem
