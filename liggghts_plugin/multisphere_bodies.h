#pragma once
// LIGGGHTS's fix multisphere as a GrainBodies (grain_bodies.h): its clumps, this rank's
// own bodies (fix multisphere moves each body to the rank of its centre), read and changed
// through its per-body arrays (liggghts_internals.h). The independent cross-check of the
// planar engine fix fdem/rigid2d (docs/fdem_integrator.md). A view: made where it is used
// (BodyView), since the arrays move when bodies are exchanged or added.
#include "liggghts_plugin/grain_bodies.h"
#include "liggghts_plugin/liggghts_internals.h"

#include <memory>

namespace LAMMPS_NS {
class FixMultisphere;
class LAMMPS;
}  // namespace LAMMPS_NS

namespace fdem {

class MultisphereBodies : public GrainBodies {
 public:
  MultisphereBodies(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::FixMultisphere& fms);
  // The registry's adapter (grain_integrators.cpp): `fix` is a fix multisphere.
  static std::unique_ptr<GrainBodies> adapt(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::Fix& fix);

  LAMMPS_NS::Fix& fix() override;
  int n() const override { return a_.n; }
  bool owns(int) const override { return true; }
  std::int64_t n_all() const override;
  std::int64_t body_id(int b) const override;
  double mass(int b) const override;
  // fdem/insert keeps a body's z axis along the world z axis, so its third principal
  // moment is the one about z.
  double inertia_z(int b) const override { return a_.inertia[b][2]; }
  double angle(int b) const override;
  Eigen::Vector2d centre(int b) const override { return {a_.xcm[b][0], a_.xcm[b][1]}; }
  Eigen::Vector2d velocity(int b) const override { return {a_.vcm[b][0], a_.vcm[b][1]}; }
  double omega_z(int b) const override { return a_.omega[b][2]; }
  Eigen::Vector2d net_force(int b) const override { return {a_.fcm[b][0], a_.fcm[b][1]}; }
  double torque_z(int b) const override { return a_.torque[b][2]; }
  void add_after_final_kick(int b, const Eigen::Vector2d& f, double tz, double dtf) override;
  void set_force(int b, const Eigen::Vector2d& f, double tz) override;
  const int* atom_body_ids() const override;
  void map_centres_affinely(const double lo[2], const double len[2],
                            const double len_new[2]) override;
  void visit_spheres_of_local_bodies(
      const std::function<void(int i, const double* centre)>& visit) const override;
  bool label_centres(int nall, std::vector<double>& centre, std::vector<char>& known,
                     const char* caller) const override;
  void check_long_run(const char* caller) const override;
  void insert_grain(const PackingGrain& g, const std::vector<PackingCircle>& circles,
                    LAMMPS_NS::bigint tag0, int type, double density) override;
  void end_insertion() override;

 private:
  // Local index of the body of atom i, or −1 (none, or a body this rank does not hold).
  int local_body_of_atom(int i) const;
  LAMMPS_NS::LAMMPS* lmp_;
  LAMMPS_NS::FixMultisphere& fms_;
  internals::BodyArrays a_;
  std::vector<int> inserted_tags_;  // bodies added by insert_grain, in order
};

}  // namespace fdem
