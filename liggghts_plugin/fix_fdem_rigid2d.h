// fix fdem/rigid2d: planar rigid bodies (clumps of spheres) for a quasi-2D sample: each
// grain has the three degrees of freedom x, y, θ, with the packing's mass and polar
// moment of inertia (docs/fix_fdem_rigid2d.md). The integrator of the clumps, where fix
// multisphere spends a third of a step on 3D bodies, quaternions and its own body
// communication.
//
// Every rank holds every body (a few thousand, 11 numbers each) and advances it
// identically; the spheres are ordinary LIGGGHTS atoms, distributed over the ranks as
// usual, each knowing its body and its offset in the body frame. Per step the body
// forces and torques are summed over the ranks once. Other styles change every copy of a
// body alike (body_access.h), so the copies need no other communication.
#ifdef FIX_CLASS

FixStyle(fdem/rigid2d, FixFdemRigid2d)

#else

#ifndef FDEM_FIX_FDEM_RIGID2D_H
#define FDEM_FIX_FDEM_RIGID2D_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixFdemRigid2d : public Fix {
 public:
  FixFdemRigid2d(LAMMPS* lmp, int narg, char** arg);
  ~FixFdemRigid2d() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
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

  // The bodies, fdem/insert's interface: the run's `n` bodies (ids 1..n) on every rank,
  // body k (0-based) set from the packing on every rank, and a local sphere i made part of
  // body k at offset (dx, dy) in the body frame.
  void create_bodies(int n);
  void set_body(int k, double x, double y, double theta, double mass, double inertia);
  void add_sphere(int i, int k, double dx, double dy);

  // Body arrays, n × 3 (x, y, z components; z unused but for the torque and ω rows, whose
  // z entry is the planar one): every rank holds every body. Rows of the body view.
  int n_bodies() const { return nbody_; }
  double** centres() const { return x_; }
  double** velocities() const { return v_; }
  double** forces() const { return f_; }
  double** torques() const { return torque_; }
  double** omegas() const { return omega_; }
  double mass(int k) const { return mass_[k]; }
  double inertia(int k) const { return inertia_[k]; }
  double angle(int k) const { return theta_[k]; }
  // Body id (1..n) of local or ghost atom i, −1 if it belongs to none.
  int body_id(int i) const { return body_[i]; }
  const int* body_ids() const { return body_; }

  // Bodies this rank counts in per-body sums, first_owned() .. first_owned()+n_owned()−1
  // (a contiguous block per rank, so that each body is counted by exactly one rank).
  int first_owned() const { return owned_begin_; }
  int n_owned() const { return owned_end_ - owned_begin_; }

 private:
  void sum_forces();         // body forces and torques from the spheres, over all ranks
  void half_kick_bodies();   // v, ω of every body by ½ dt
  void set_spheres(bool move);  // local spheres' v, ω (and with move x) from their bodies
  void update_rotations();   // cos θ, sin θ of every body
  void set_owned_range();
  void check_bodies_complete(const char* when);

  int nbody_ = 0;
  double **x_ = nullptr, **v_ = nullptr, **f_ = nullptr, **torque_ = nullptr,
         **omega_ = nullptr;
  std::vector<double> theta_, mass_, inertia_, cos_, sin_;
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
