// fix fdem/rigid2d: planar rigid bodies (clumps of spheres) for a quasi-2D sample: each
// grain has the three degrees of freedom x, y, θ, with the packing's mass and polar
// moment of inertia (docs/fix_fdem_rigid2d.md). The integrator of the clumps, where fix
// multisphere spends a third of a step on 3D bodies, quaternions and its own body
// communication.
//
// Every rank holds every body (a few thousand PlanarBody records, core/planar_rigid_body.h,
// advanced by core's steps) and advances it identically; the spheres are ordinary
// LIGGGHTS atoms, distributed over the ranks as usual, each knowing its body and its
// offset in the body frame. Per step the body
// forces and torques are summed over the ranks once. Other styles change every copy of a
// body alike (grain_bodies.h), so the copies need no other communication.
#ifdef FIX_CLASS

FixStyle(fdem/rigid2d, FixFdemRigid2d)

#else

#ifndef FDEM_FIX_FDEM_RIGID2D_H
#define FDEM_FIX_FDEM_RIGID2D_H

#include "liggghts_plugin/grain_bodies.h"

#include "core/planar_rigid_body.h"

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixFdemRigid2d : public Fix, public fdem::GrainBodies {
 public:
  FixFdemRigid2d(LAMMPS* lmp, int narg, char** arg);
  ~FixFdemRigid2d() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
  int modify_param(int narg, char** arg) override;
  void initial_integrate(int) override;
  void final_integrate() override;

  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int delflag) override;
  void set_arrays(int i) override;
  int pack_exchange(int i, double* buf) override;
  int unpack_exchange(int nlocal, double* buf) override;
  int pack_restart(int i, double* buf) override;
  void unpack_restart(int nlocal, int nth) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  int pack_comm(int n, int* list, double* buf, int pbc_flag, int* pbc) override;
  void unpack_comm(int n, int first, double* buf) override;
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;
  double memory_usage() override;

  // The bodies as the other styles see them (grain_bodies.h): every body of the run on
  // every rank, body b (0-based) with id b + 1; this rank owns a contiguous block of them
  // (so that each body is counted by exactly one rank in per-body sums).
  Fix& fix() override { return *this; }
  int n() const override { return static_cast<int>(bodies_.size()); }
  bool owns(int b) const override { return b >= owned_begin_ && b < owned_end_; }
  std::int64_t n_all() const override { return n(); }
  std::int64_t body_id(int b) const override { return b + 1; }
  double mass(int b) const override { return body(b).mass; }
  double inertia_z(int b) const override { return body(b).inertia; }
  double angle(int b) const override;
  Eigen::Vector2d centre(int b) const override { return body(b).x; }
  Eigen::Vector2d velocity(int b) const override { return body(b).v; }
  double omega_z(int b) const override { return body(b).omega; }
  Eigen::Vector2d net_force(int b) const override { return body(b).force; }
  double torque_z(int b) const override { return body(b).torque; }
  void add_after_final_kick(int b, const Eigen::Vector2d& f, double tz, double dtf) override;
  void set_force(int b, const Eigen::Vector2d& f, double tz) override;
  const int* atom_body_ids() const override { return body_; }
  void map_centres_affinely(const double lo[2], const double len[2],
                            const double len_new[2]) override;
  // In the table's memory order, not by body id ("Memory order" in the doc page).
  fdem::PlanarBody* planar_records() override { return bodies_.data(); }
  fdem::ReplicatedBodies replicated() const override;
  void visit_spheres_of_local_bodies(
      const std::function<void(int i, const double* centre)>& visit) const override;
  bool label_centres(int nall, std::vector<double>& centre, std::vector<char>& known,
                     const char* caller) const override;
  bool final_integrate_sets_sphere_velocities() const override { return true; }
  // Insertion: every body set from the packing on every rank, then each local sphere
  // told its body and its offset in the body frame.
  void begin_insertion(const fdem::Packing& pk, const std::string& dir) override;
  void insert_grain(const fdem::PackingGrain& g, const std::vector<fdem::PackingCircle>& circles,
                    bigint tag0, int type, double density) override;
  void end_insertion() override;

 private:
  void create_bodies(int n);
  void sum_forces();         // body forces and torques from the spheres, over all ranks
  void set_spheres(bool move);  // local spheres' v, ω (and with move x) from their bodies
  void set_owned_range();
  void check_bodies_complete(const char* when);
  void order_bodies();  // the table in strip order of the centres (core/strip_order.h)
  void index_atoms();   // record_of_atom_ from the body ids
  fdem::PlanarBody& body(int b) { return bodies_[slot_[b]]; }
  const fdem::PlanarBody& body(int b) const { return bodies_[slot_[b]]; }

  // Body b (id b + 1) is the record bodies_[slot_[b]]: the records lie in the order the
  // per-sphere passes meet them (order_bodies), or by id (fix_modify order ids).
  std::vector<fdem::PlanarBody> bodies_;
  std::vector<int> slot_;
  bool strip_order_ = true;
  bigint next_order_ = 0;  // the step from which pre_neighbor orders the table again
  // Per atom (local + ghost) as of the last neighbour build: its body's record, or −1.
  std::vector<int> record_of_atom_;
  std::vector<double> sums_;      // 3 per body: force x, y, torque (this rank's spheres)
  std::vector<double> gathered_;  // every rank's sums_, in rank order
  int owned_begin_ = 0, owned_end_ = 0;

  int* body_ = nullptr;           // per atom (local + ghost): body id or −1
  double** displace_ = nullptr;   // per local atom: offset in the body frame (x, y)
  double dtv_ = 0.0, dtf_ = 0.0;
};

}  // namespace LAMMPS_NS

#endif
#endif
