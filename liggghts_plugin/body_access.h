#pragma once
// The grains of the run as rigid bodies in the plane (one body per grain), for the
// project's styles, whichever integrator moves them: BodyView finds the run's one
// integrator of the grains (grain_integrators.h) and hands it out as a GrainBodies
// (grain_bodies.h); the tables below read every body through it.
#include "liggghts_plugin/grain_bodies.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
class Fix;
}  // namespace LAMMPS_NS

namespace fdem {

struct BodyState {
  std::int64_t id = -1;           // body id (= grain id + 1)
  Eigen::Vector2d xcm{0, 0};      // centre of mass (x, y), wrapped into the box
  double angle = 0.0;             // orientation about z, (−π, π]
  double mass = 0.0;              // kg
  double inertia_z = 0.0;         // moment of inertia about z through xcm (kg·m²)
  Eigen::Vector2d vcm{0, 0};      // velocity of the centre of mass (x, y)
  double omega_z = 0.0;           // angular velocity about z
};

// This rank's bodies: the run's integrator of the grains. A view: construct it where it
// is used (an adapter reads the integrator's current arrays, which move when atoms are
// exchanged or bodies added). The constructor is error->all naming `caller` unless the run
// has exactly one integrator of the grains (one fix of a style of grain_integrators()).
class BodyView {
 public:
  BodyView(LAMMPS_NS::LAMMPS* lmp, const char* caller);
  // Not of a temporary view: an adapter ends with its view.
  GrainBodies& operator*() const& { return *bodies_; }
  GrainBodies& operator*() const&& = delete;
  GrainBodies* operator->() const { return bodies_; }

 private:
  std::unique_ptr<GrainBodies> adapter_;  // for a fix of LIGGGHTS's own
  GrainBodies* bodies_ = nullptr;
};

// error->all naming `caller` unless `fix` comes after the integrator of the bodies in the
// fix list, for fixes that must act on what it did in the same hook.
void require_after_integrator(LAMMPS_NS::LAMMPS* lmp, const LAMMPS_NS::Fix* fix,
                              const char* caller);

// Bodies owned by this rank (each body is owned by exactly one rank), in local order.
std::vector<BodyState> local_bodies(LAMMPS_NS::LAMMPS* lmp, const char* caller);

// All bodies of the run on every rank, sorted by id (collective call: every rank must
// call it at the same point).
class BodyTable {
 public:
  BodyTable() = default;
  explicit BodyTable(std::vector<BodyState> sorted_by_id);
  const std::vector<BodyState>& bodies() const { return bodies_; }
  // nullptr when no body has this id.
  const BodyState* find(std::int64_t id) const;

 private:
  std::vector<BodyState> bodies_;
  std::vector<int> index_of_id_;  // id → position in bodies_, −1 if absent
};
BodyTable all_bodies(LAMMPS_NS::LAMMPS* lmp, const char* caller);

}  // namespace fdem
