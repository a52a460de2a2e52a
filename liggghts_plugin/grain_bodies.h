#pragma once
// GrainBodies: the integrator of the grains as every other style of the project sees it,
// one rigid body in the plane per grain, whichever fix moves them (the registered ones:
// liggghts_plugin/grain_integrators.cpp). fix fdem/rigid2d and fix fdem/nve/disc implement
// it, fix multisphere (LIGGGHTS's own) through an adapter (multisphere_bodies.h). The
// styles hold a GrainBodies and never ask which integrator it is, as LAMMPS's box
// controllers call fix[i]->deform() on whichever rigid fix the run has.
//
// Body ids: fdem/insert gives grain i (packing id) the body id i+1 on any number of MPI
// ranks (core/packing_reader.h): the multisphere body tag, the sphere's atom tag, or the
// fdem/rigid2d body row + 1. Every style that reads bodies relies on this; keep it stable.
#include "core/planar_rigid_body.h"

#include "lmptype.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class Fix;
}

namespace fdem {

struct Packing;
struct PackingCircle;
struct PackingGrain;

// The body table of an integrator that holds every body on every rank as PlanarBody
// records, and each atom's (local and ghost) record in it: what the per-sphere passes read
// directly (for_each_sphere_of_local_bodies, SphereBodyCentres). Empty for the others, and
// while the per-atom records are out of date (between runs, after atoms came or went).
struct ReplicatedBodies {
  const PlanarBody* bodies = nullptr;  // the records, in the integrator's memory order
  const int* atom_record = nullptr;    // per atom (local + ghost): its body's record, or −1
  int n_local_atoms = 0;
  explicit operator bool() const { return bodies != nullptr; }
};

class GrainBodies {
 public:
  virtual ~GrainBodies() = default;

  // The fix that integrates the bodies (for styles that must come after it).
  virtual LAMMPS_NS::Fix& fix() = 0;

  // The bodies this rank holds, 0 <= b < n(): those it owns for fix multisphere and plain
  // spheres; every body of the run for fdem/rigid2d, whose copies every rank advances
  // alike. A style that changes bodies changes all n() of them (the same change on every
  // rank); a per-body sum over ranks counts body b only where owns(b) (each body is owned
  // by exactly one rank).
  virtual int n() const = 0;
  virtual bool owns(int b) const = 0;
  virtual std::int64_t n_all() const = 0;  // bodies of the run (collective count)
  virtual std::int64_t body_id(int b) const = 0;
  virtual double mass(int b) const = 0;
  virtual double inertia_z(int b) const = 0;  // about z through the centre (kg·m²)
  virtual double angle(int b) const = 0;      // orientation about z, (−π, π]
  virtual Eigen::Vector2d centre(int b) const = 0;  // may lie outside the box (plain spheres)
  virtual Eigen::Vector2d velocity(int b) const = 0;
  virtual double omega_z(int b) const = 0;
  // Net force (x, y) and torque about z of the step, as the closing half kick uses them.
  virtual Eigen::Vector2d net_force(int b) const = 0;
  virtual double torque_z(int b) const = 0;

  // Adds a force (x, y) and a torque about z to body b after the integrator's closing
  // half kick of this step: the kick's share (dtf = ½ dt in force units) is added to the
  // velocities, the stored force to the next step's opening kick.
  virtual void add_after_final_kick(int b, const Eigen::Vector2d& f, double tz, double dtf) = 0;
  // Replaces body b's force and torque of the step (restart files).
  virtual void set_force(int b, const Eigen::Vector2d& f, double tz) = 0;

  // Per atom (local and ghost): the body id, −1 if it belongs to no body. Read per sphere.
  virtual const int* atom_body_ids() const = 0;

  // The box move (fix fdem/biaxial): every body centre this rank holds keeps its
  // fractional coordinates (old box lo, len → new len, origin fixed). The spheres have been
  // moved already (rigidly with their bodies' new centres).
  virtual void map_centres_affinely(const double lo[2], const double len[2],
                                    const double len_new[2]) = 0;

  // The n() bodies as PlanarBody records in the integrator's order (not necessarily by
  // id: a per-body operation must not depend on the order) that a style may change in place,
  // for an integrator that keeps them so (fix fdem/rigid2d); nullptr for the others, where
  // the calls above serve. A pass over every body each step (fix fdem/damping) then makes
  // no virtual call per body.
  virtual PlanarBody* planar_records() { return nullptr; }

  // See for_each_sphere_of_local_bodies below.
  virtual ReplicatedBodies replicated() const { return {}; }
  virtual void visit_spheres_of_local_bodies(
      const std::function<void(int i, const double* centre)>& visit) const = 0;

  // For SphereBodyCentres: the body centre of every atom copy (local and ghost, `nall`)
  // this rank knows, with known[i] = 1; returns whether the other copies are to be told
  // by neighbour communication (false: this rank knows every copy's centre).
  virtual bool label_centres(int nall, std::vector<double>& centre, std::vector<char>& known,
                             const char* caller) const = 0;

  // Whether final_integrate() sets every sphere's velocity from its body, with no style
  // reading sphere velocities between post_force and it (fix fdem/biaxial then need not
  // take its streaming velocities off again).
  virtual bool final_integrate_sets_sphere_velocities() const { return false; }
  // error->all naming `caller` if the run lacks what this integrator needs for a long
  // controlled run (fix fdem/biaxial's init).
  virtual void check_long_run(const char* caller) const {}

  // fdem/insert: before any grain, every rank, with the whole packing (checks it can run
  // it, sets up bodies held on every rank); each grain this rank owns, its spheres with
  // tags tag0.. (or one sphere with tag = body id) and its body; after the global atom
  // count and the atom map are set, what the insertion still needs (body tags, keeping the
  // per-atom values through the first setup).
  virtual void begin_insertion(const Packing& pk, const std::string& dir) {}
  virtual void insert_grain(const PackingGrain& g, const std::vector<PackingCircle>& circles,
                            LAMMPS_NS::bigint tag0, int type, double density) = 0;
  virtual void end_insertion() = 0;
};

// Calls visit(i, centre) for spheres i of this rank, centre being its body's centre,
// which may lie in another periodic image; over all ranks, every sphere of the run is
// visited exactly once (a multisphere body's spheres by the body's owner, through the
// copy fix multisphere sums its force from; otherwise each local atom). Inline over the
// body table of an integrator that replicates it (fix fdem/rigid2d: a pass over the local
// spheres every servo step), else through the integrator.
template <class Visit>
void for_each_sphere_of_local_bodies(const GrainBodies& bodies, Visit&& visit) {
  if (const ReplicatedBodies r = bodies.replicated()) {
    for (int i = 0; i < r.n_local_atoms; ++i)
      if (const int k = r.atom_record[i]; k >= 0) visit(i, r.bodies[k].x.data());
    return;
  }
  bodies.visit_spheres_of_local_bodies(visit);
}

}  // namespace fdem
