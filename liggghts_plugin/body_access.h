#pragma once
// The grains of the run as rigid bodies in the plane (one body per grain), for the
// project's styles, whichever integrator moves them:
//   multisphere  fix multisphere's clumps (any packing);
//   spheres      plain spheres of fix fdem/nve/disc, one per grain (a D3 = 0 packing,
//                every grain one circle): the sphere is the body;
//   rigid2d      fix fdem/rigid2d's planar bodies (any packing), held by every rank.
// Every style reads and changes bodies through BodyView, so none of them branches on
// the integrator.
//
// Body ids: fdem/insert gives grain i (packing id) the body id i+1 on any number of MPI
// ranks (core/packing_reader.h): the multisphere body tag, or the sphere's atom tag.
// Every style that reads bodies relies on this header; keep it stable.
#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
class FixMultisphere;
class FixFdemNveDisc;
class FixFdemRigid2d;
class Fix;
}  // namespace LAMMPS_NS

namespace fdem {

enum class Integrator { kMultisphere, kSpheres, kRigid2d };

struct BodyState {
  std::int64_t id = -1;           // body id (= grain id + 1)
  Eigen::Vector2d xcm{0, 0};      // centre of mass (x, y), wrapped into the box
  double angle = 0.0;             // orientation about z, (−π, π]
  double mass = 0.0;              // kg
  double inertia_z = 0.0;         // moment of inertia about z through xcm (kg·m²)
  Eigen::Vector2d vcm{0, 0};      // velocity of the centre of mass (x, y)
  double omega_z = 0.0;           // angular velocity about z
};

// This rank's bodies and the spheres that make them up. A view: construct it where it
// is used (it reads the integrator's current arrays, which move when atoms are exchanged
// or bodies added). The constructor is error->all naming `caller` unless the run has
// exactly one integrator of the grains (one fix multisphere, fdem/nve/disc or
// fdem/rigid2d).
class BodyView {
 public:
  BodyView(LAMMPS_NS::LAMMPS* lmp, const char* caller);

  Integrator integrator() const {
    return ms_ ? Integrator::kMultisphere : rigid_ ? Integrator::kRigid2d : Integrator::kSpheres;
  }
  // The fix that integrates the bodies (for styles that must come after it).
  LAMMPS_NS::Fix* integrator_fix() const;
  LAMMPS_NS::FixMultisphere* multisphere() const { return ms_; }  // nullptr for spheres
  LAMMPS_NS::FixFdemNveDisc* discs() const { return discs_; }     // nullptr unless spheres
  LAMMPS_NS::FixFdemRigid2d* rigid2d() const { return rigid_; }   // nullptr unless rigid2d

  // The bodies this rank holds, 0 <= b < n(): those it owns for fix multisphere and plain
  // spheres; every body of the run for fdem/rigid2d, whose copies every rank advances
  // alike. A style that changes bodies changes all n() of them (the same change on every
  // rank); a per-body sum over ranks counts body b only where owns(b) (each body is owned
  // by exactly one rank).
  int n() const { return n_; }
  bool owns(int b) const { return !rigid_ || (b >= owned_begin_ && b < owned_end_); }
  std::int64_t id(int b) const;
  double mass(int b) const;
  double inertia_z(int b) const;
  double angle(int b) const;
  const double* centre(int b) const { return xcm_[b]; }  // x, y (z = 0)
  const double* velocity(int b) const { return vcm_[b]; }
  // Net force (x, y) and torque about z of the step, as the integrator's closing half
  // kick uses them.
  const double* force(int b) const { return fcm_[b]; }
  double torque_z(int b) const { return torque_[b][2]; }
  double omega_z(int b) const { return omega_[b][2]; }
  // Bodies of the run (collective count).
  std::int64_t n_all() const;

  // Adds a force (x, y) and a torque about z to body b after the integrator's closing
  // half kick of this step: the kick's share (dtf = ½ dt in force units) is added to the
  // velocities, the stored force to the next step's opening kick.
  void add_after_final_kick(int b, double fx, double fy, double tz, double dtf) const;
  // Replaces body b's force and torque of the step (restart files).
  void set_force(int b, double fx, double fy, double tz) const;

  // Body id of atom i (local or ghost), −1 if it belongs to no body.
  std::int64_t body_of_atom(int i) const;
  // Calls visit(i, centre) for spheres i of this rank, centre being its body's centre,
  // which may lie in another periodic image; over all ranks, every sphere of the run is
  // visited exactly once (a multisphere body's spheres by the body's owner, through the
  // copy fix multisphere sums its force from; otherwise each local atom).
  // Inline for fix fdem/rigid2d (a pass over the local spheres every servo step).
  template <class Visit>
  void for_each_sphere_of_local_bodies(Visit&& visit) const {
    if (const int* ids = rigid_body_ids()) {
      double* const* centres = rigid_centres();
      for (int i = 0, n = n_local_atoms(); i < n; ++i)
        if (const int id = ids[i]; id > 0) visit(i, centres[id - 1]);
      return;
    }
    for_each_sphere_of_other_bodies(visit);
  }
  // The box move: every body centre this rank holds keeps its fractional coordinates (old
  // box lo, len → new len, origin fixed). A plain sphere is its own centre: fix
  // fdem/biaxial moves it with the spheres (the same affine map), so there is nothing to
  // do here.
  void map_centres_affinely(const double lo[2], const double len[2],
                            const double len_new[2]) const;

 private:
  // fix fdem/rigid2d's per-atom body ids (atom->molecule) and body centres, nullptr for
  // the other integrators; the local atom count.
  const int* rigid_body_ids() const;
  double* const* rigid_centres() const;
  int n_local_atoms() const;
  // for_each_sphere_of_local_bodies for fix multisphere and plain spheres.
  void for_each_sphere_of_other_bodies(
      const std::function<void(int i, const double* centre)>& visit) const;
  LAMMPS_NS::LAMMPS* lmp_;
  LAMMPS_NS::FixMultisphere* ms_ = nullptr;
  LAMMPS_NS::FixFdemNveDisc* discs_ = nullptr;
  LAMMPS_NS::FixFdemRigid2d* rigid_ = nullptr;
  int n_ = 0;
  int owned_begin_ = 0, owned_end_ = 0;  // rigid2d: the bodies this rank owns
  double **xcm_ = nullptr, **vcm_ = nullptr, **fcm_ = nullptr, **torque_ = nullptr;
  double **omega_ = nullptr, **angmom_ = nullptr, **inertia_ = nullptr, **ex_space_ = nullptr;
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
