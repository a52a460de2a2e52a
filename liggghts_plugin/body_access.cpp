#include "liggghts_plugin/body_access.h"

#include "liggghts_plugin/allgather_doubles.h"
#include "liggghts_plugin/grain_integrators.h"

#include "core/periodic.h"

#include "domain.h"
#include "error.h"
#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include <mpi.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace fdem {

using namespace LAMMPS_NS;

BodyView::BodyView(LAMMPS* lmp, const char* caller) {
  const GrainIntegrator* found = nullptr;
  int count = 0;
  for (const GrainIntegrator& g : grain_integrators()) {
    const int n = lmp->modify->n_fixes_style(g.fix_style);
    if (n > 0) found = &g;
    count += n;
  }
  if (count != 1) {
    std::string counts;
    for (const GrainIntegrator& g : grain_integrators())
      counts += fmt::format("{}{} fix {}", counts.empty() ? "" : ", ",
                            lmp->modify->n_fixes_style(g.fix_style), g.fix_style);
    lmp->error->all(FLERR, fmt::format("{} requires exactly one integrator of the grains "
                                       "(fdem/integrator {}); found {}", caller,
                                       grain_integrator_names(), counts).c_str());
  }
  Fix* fix = lmp->modify->find_fix_style(found->fix_style, 0);
  if (found->adapter) {
    adapter_ = found->adapter(lmp, *fix);
    bodies_ = adapter_.get();
  } else {
    bodies_ = dynamic_cast<GrainBodies*>(fix);
  }
}

void require_after_integrator(LAMMPS* lmp, const Fix* fix, const char* caller) {
  const Fix* integrator = &BodyView(lmp, caller)->fix();
  int me = -1, it = -1;
  for (int f = 0; f < lmp->modify->nfix; ++f) {
    if (lmp->modify->fix[f] == fix) me = f;
    if (lmp->modify->fix[f] == integrator) it = f;
  }
  if (me < it)
    lmp->error->all(FLERR, fmt::format("{} must be defined after fix {} ({})", caller,
                                       integrator->id, integrator->style).c_str());
}

std::vector<BodyState> local_bodies(LAMMPS* lmp, const char* caller) {
  const BodyView view(lmp, caller);
  const GrainBodies& bodies = *view;
  const Domain* domain = lmp->domain;
  std::vector<BodyState> out;
  for (int b = 0; b < bodies.n(); ++b) {
    if (!bodies.owns(b)) continue;
    BodyState& s = out.emplace_back();
    s.id = bodies.body_id(b);
    // A plain sphere is wrapped into the box only when atoms are re-neighboured.
    const Eigen::Vector2d c = bodies.centre(b);
    s.xcm = {domain->boxlo[0] + wrap_periodic(c[0] - domain->boxlo[0], domain->xprd),
             domain->boxlo[1] + wrap_periodic(c[1] - domain->boxlo[1], domain->yprd)};
    s.angle = bodies.angle(b);
    s.mass = bodies.mass(b);
    s.inertia_z = bodies.inertia_z(b);
    s.vcm = bodies.velocity(b);
    s.omega_z = bodies.omega_z(b);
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
  constexpr int kFields = 9;
  const std::vector<BodyState> mine = local_bodies(lmp, caller);
  std::vector<double> send;
  send.reserve(mine.size() * kFields);
  for (const BodyState& b : mine)
    send.insert(send.end(), {static_cast<double>(b.id), b.xcm.x(), b.xcm.y(), b.angle,
                             b.mass, b.inertia_z, b.vcm.x(), b.vcm.y(), b.omega_z});
  const std::vector<double> recv = allgather_doubles(send, lmp->world);
  std::vector<BodyState> all(recv.size() / kFields);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const double* r = &recv[i * kFields];
    all[i].id = static_cast<std::int64_t>(r[0]);
    all[i].xcm = {r[1], r[2]};
    all[i].angle = r[3];
    all[i].mass = r[4];
    all[i].inertia_z = r[5];
    all[i].vcm = {r[6], r[7]};
    all[i].omega_z = r[8];
  }
  std::sort(all.begin(), all.end(),
            [](const BodyState& a, const BodyState& b) { return a.id < b.id; });
  return BodyTable(std::move(all));
}

}  // namespace fdem
