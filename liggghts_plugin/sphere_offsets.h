#pragma once
// SphereOffsets: the offset x_i − xcm(body of i) of every sphere from its multisphere body's
// centre of mass, on every rank that holds the sphere (local, and on request ghost),
// without gathering the bodies on every rank.
//
// Only the rank that owns a body knows its centre, but fix multisphere guarantees that it
// holds every sphere of the body, as local atom or ghost. So that rank computes the
// offsets of all its copies, and two neighbour communications (reverse: ghost copy → the
// sphere's owner; forward: owner → its ghosts) bring each offset to where it is needed.
// Offsets are minimum images: a sphere lies within its grain, far closer to its centre
// than half a box length, so they are the same for every periodic copy.
#include <Eigen/Core>

#include <memory>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace fdem {

class SphereOffsetComm;  // internal: the communication hooks (sphere_offsets.cpp)

class SphereOffsets {
 public:
  // `caller` names the style in error messages.
  SphereOffsets(LAMMPS_NS::LAMMPS* lmp, const char* caller);
  ~SphereOffsets();
  SphereOffsets(const SphereOffsets&) = delete;
  SphereOffsets& operator=(const SphereOffsets&) = delete;

  // Collective: every rank must call it at the same point. Afterwards offset(i) holds the
  // offset of every local sphere i, and of every ghost too if `with_ghosts`. Atoms that
  // belong to no body get none. A local sphere whose body no rank owns is an error naming
  // the sphere, the body and the positions.
  void update(bool with_ghosts);

  Eigen::Vector2d offset(int i) const { return {offset_[2 * i], offset_[2 * i + 1]}; }

 private:
  friend class SphereOffsetComm;
  LAMMPS_NS::LAMMPS* lmp_;
  const char* caller_;
  std::unique_ptr<SphereOffsetComm> comm_;
  std::vector<double> offset_;  // 2 per atom (local + ghost)
  std::vector<char> known_;     // 1 once offset_ holds the atom's value
};

}  // namespace fdem
