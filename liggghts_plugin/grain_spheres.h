#pragma once
// The spheres of a packing's grain as LIGGGHTS atoms, as fdem/insert creates them for any
// integrator (grain_bodies.h, insert_grain): each at rest in the plane, carrying the body
// mass (LIGGGHTS's convention, so that a contact's effective mass is that of the two
// bodies), with the per-atom values of every fix set as the create_atoms command sets them.
#include "core/packing_reader.h"

#include "lmptype.h"

#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace fdem {

// One sphere at (x, y, 0) with this tag; returns its local index.
int create_sphere(LAMMPS_NS::LAMMPS* lmp, double x, double y, LAMMPS_NS::bigint tag,
                  double radius, double mass, int type, double density);

// The spheres of grain g owned by this rank, tags tag0.., at exactly the positions the
// integrator regenerates from the body, x + R(θ)·d; returns the offsets d (body frame) in
// circle order. The caller makes them a body; the first sphere's local index is the atom
// count before the call.
std::vector<Vec2> create_grain_spheres(LAMMPS_NS::LAMMPS* lmp, const PackingGrain& g,
                                       const std::vector<PackingCircle>& circles,
                                       LAMMPS_NS::bigint tag0, int type, double density);

}  // namespace fdem
