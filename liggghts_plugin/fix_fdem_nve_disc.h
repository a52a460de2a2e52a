// fix fdem/nve/disc: velocity-Verlet integration of plain spheres as the discs of a
// D3 = 0 packing, in the plane: x, y from the force and rmass, ω_z from the torque and
// the packing's polar moment of inertia, and the orientation θ accumulated from ω_z
// (docs/fix_fdem_nve_disc.md). The integrator of the sphere path, where fix multisphere
// would spend most of a disc step on one-sphere bodies.
#ifdef FIX_CLASS

FixStyle(fdem/nve/disc, FixFdemNveDisc)

#else

#ifndef FDEM_FIX_FDEM_NVE_DISC_H
#define FDEM_FIX_FDEM_NVE_DISC_H

#include "liggghts_plugin/grain_bodies.h"

#include "core/planar_rigid_body.h"

#include "fix.h"

namespace LAMMPS_NS {

class FixPropertyAtom;

class FixFdemNveDisc : public Fix, public fdem::GrainBodies {
 public:
  // The fix property/atom holding every sphere's polar inertia (kg·m², column 0) and
  // orientation (rad, column 1), which the input script defines before this fix:
  //   fix ID all property/atom fdemDisc vector yes no no 0 0
  static constexpr const char* kProperty = "fdemDisc";

  FixFdemNveDisc(LAMMPS* lmp, int narg, char** arg);
  int setmask() override;
  void init() override;
  void initial_integrate(int) override;
  void final_integrate() override;

  // The bodies as the other styles see them (grain_bodies.h): each local sphere is a
  // body, body b the local atom b, its id the atom tag; the sphere's position is the
  // body's centre, on every copy of it.
  Fix& fix() override { return *this; }
  int n() const override;
  bool owns(int) const override { return true; }
  std::int64_t n_all() const override;
  std::int64_t body_id(int b) const override;
  double mass(int b) const override;
  double inertia_z(int b) const override;
  double angle(int b) const override;
  Eigen::Vector2d centre(int b) const override;
  Eigen::Vector2d velocity(int b) const override;
  double omega_z(int b) const override;
  Eigen::Vector2d net_force(int b) const override;
  double torque_z(int b) const override;
  void add_after_final_kick(int b, const Eigen::Vector2d& f, double tz, double dtf) override;
  void set_force(int b, const Eigen::Vector2d& f, double tz) override;
  const int* atom_body_ids() const override;
  // fix fdem/biaxial moves the spheres with the box (the same affine map): nothing to do.
  void map_centres_affinely(const double[2], const double[2], const double[2]) override {}
  void visit_spheres_of_local_bodies(
      const std::function<void(int i, const double* centre)>& visit) const override;
  bool label_centres(int nall, std::vector<double>& centre, std::vector<char>& known,
                     const char* caller) const override;
  // Insertion: a disc packing only (one circle per grain, at the grain's centroid), each
  // grain one sphere with tag = body id, the grain's mass, polar inertia and orientation.
  void begin_insertion(const fdem::Packing& pk, const std::string& dir) override;
  void insert_grain(const fdem::PackingGrain& g, const std::vector<fdem::PackingCircle>& circles,
                    bigint tag0, int type, double density) override;
  void end_insertion() override;

 private:
  // Sphere i as the body it is, and its state stored back (x, θ, v, ω, force, torque).
  fdem::PlanarBody body(int i) const;
  void store(int i, const fdem::PlanarBody& b);
  void half_kick();  // v and ω_z by ½ dt of the force and torque
  FixPropertyAtom& property() const;
  double** values() const;  // the property's columns, per local atom
  mutable FixPropertyAtom* property_ = nullptr;
  double dtv_ = 0.0, dtf_ = 0.0;
};

}  // namespace LAMMPS_NS

#endif
#endif
