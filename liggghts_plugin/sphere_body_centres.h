#pragma once
// SphereBodyCentres: the centre of mass xcm of every sphere's multisphere body, as the
// body's owner stores it, on every rank that holds the sphere (local, and on request
// ghost), without gathering the bodies on every rank.
//
// Only the rank that owns a body knows its centre, but fix multisphere guarantees that it
// holds every sphere of the body, as local atom or ghost. So that rank labels all its
// copies, and two neighbour communications (reverse: ghost copy → the sphere's owner;
// forward: owner → its ghosts) bring the centre to every copy. The centre may lie in
// another periodic image than the copy: offsets from it need a minimum image (a sphere is
// far closer to its centre than half a box length); displacements of it do not.
// A plain sphere (fix fdem/nve/disc) is its own body: its centre is its position, on
// every copy, without communication.
// With fix fdem/rigid2d every rank holds every body: no communication either, and no copy
// (centre() reads the body table, GrainBodies::replicated()).
#include "liggghts_plugin/grain_bodies.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace fdem {

class SphereBodyCentreComm;  // internal: the communication hooks (sphere_body_centres.cpp)

class SphereBodyCentres {
 public:
  // Values per atom of its neighbour communication (centre; known flag + centre), which
  // reuses the buffers of the integrator's fix (GrainBodies::label_centres checks they fit).
  static constexpr int kForward = 2, kReverse = 3;

  // `caller` names the style in error messages.
  SphereBodyCentres(LAMMPS_NS::LAMMPS* lmp, const char* caller);
  ~SphereBodyCentres();
  SphereBodyCentres(const SphereBodyCentres&) = delete;
  SphereBodyCentres& operator=(const SphereBodyCentres&) = delete;

  // Collective: every rank must call it at the same point. Afterwards centre(i) holds the
  // body centre of every local sphere i, and of every ghost too if `with_ghosts`. Atoms
  // that belong to no body get none. A local sphere whose body no rank owns is an error
  // naming the sphere, the body and the positions.
  void update(bool with_ghosts);

  Eigen::Vector2d centre(int i) const {
    if (replicated_) {
      const int k = replicated_.atom_record[i];
      return k >= 0 ? replicated_.bodies[k].x : Eigen::Vector2d(0, 0);
    }
    return {centre_[2 * i], centre_[2 * i + 1]};
  }

 private:
  friend class SphereBodyCentreComm;
  LAMMPS_NS::LAMMPS* lmp_;
  const char* caller_;
  std::unique_ptr<SphereBodyCentreComm> comm_;
  std::vector<double> centre_;  // 2 per atom (local + ghost)
  std::vector<char> known_;     // 1 once centre_ holds the atom's value
  ReplicatedBodies replicated_;  // as of the last update(), if the integrator has one
};

}  // namespace fdem
