#pragma once
// Per-body data of the multisphere clumps (one body per grain), for the project's styles.
//
// Body ids are the multisphere body tags: fdem/insert gives grain i (packing id) the
// body tag i+1, independent of the number of MPI ranks (core/packing_reader.h).
// Every style that reads bodies relies on this header; keep it stable.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
class FixMultisphere;
class Fix;
}  // namespace LAMMPS_NS

namespace fdem {

struct BodyState {
  std::int64_t id = -1;           // multisphere body tag (= grain id + 1)
  Eigen::Vector2d xcm{0, 0};      // centre of mass (x, y), wrapped into the box
  double angle = 0.0;             // orientation about z, atan2 of the body x axis, (−π, π]
  double mass = 0.0;              // kg
  double inertia_z = 0.0;         // moment of inertia about z through xcm (kg·m²)
};

// The one fix multisphere of the run; error->all naming `caller` if there is none or
// more than one.
LAMMPS_NS::FixMultisphere& find_fix_multisphere(LAMMPS_NS::LAMMPS* lmp, const char* caller);

// error->all naming `caller` unless `fix` comes after the fix multisphere in the fix list,
// for fixes that must act on what fix multisphere did in the same hook.
void require_after_fix_multisphere(LAMMPS_NS::LAMMPS* lmp, const LAMMPS_NS::Fix* fix,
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
