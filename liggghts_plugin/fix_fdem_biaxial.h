// fix fdem/biaxial: controls the periodic box in x and y, each axis at a constant strain
// rate, at a target stress through a servo, or at the length that keeps the cell's area
// (undrained), y also through strain cycles, remapping the bodies (multisphere clumps or
// plain spheres) affinely (docs/fix_fdem_biaxial.md).
#ifdef FIX_CLASS

FixStyle(fdem/biaxial, FixFdemBiaxial)

#else

#ifndef FDEM_FIX_FDEM_BIAXIAL_H
#define FDEM_FIX_FDEM_BIAXIAL_H

#include "fix.h"

#include "core/strain_cycles.h"
#include "core/undrained_path.h"
#include "liggghts_plugin/box_servo.h"
#include "liggghts_plugin/servo_oscillation.h"
#include "liggghts_plugin/sphere_body_centres.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixFdemBiaxial : public Fix {
 public:
  FixFdemBiaxial(LAMMPS* lmp, int narg, char** arg);
  ~FixFdemBiaxial() override;
  int setmask() override;
  void init() override;
  void setup(int vflag) override;
  void post_integrate() override;
  void post_force(int vflag) override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int i) override;
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;
  // The streaming velocities are per-atom data that follow the atoms when LAMMPS sorts
  // or exchanges them between the velocity update and the forces (kStreamValues each).
  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int delflag) override;
  int pack_exchange(int i, double* buf) override;
  int unpack_exchange(int nlocal, double* buf) override;
  // ... and are per-atom restart data: a resumed run adds to each sphere the streaming
  // velocity the interrupted run would have added (the same bits).
  int pack_restart(int i, double* buf) override;
  void unpack_restart(int nlocal, int nth) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  // The settings of the run (keyword `settings`) that differ from those the restart file
  // records, accepted with `allow_changed_settings 1`, one line each ("" if none): fix
  // fdem/csv writes them as comment lines above its header.
  const std::string& changed_settings_note() const { return changed_settings_note_; }

 private:
  struct Axis {
    bool stress_controlled = false;
    bool undrained = false;  // its length keeps Lx·Ly at the reference area
    fdem::ServoSettings settings;
    fdem::StressServo servo;
    double rate = 0.0;   // current (dL/dt)/L, 1/s
    double sigma = 0.0;  // last measured stress on this axis (Pa)
    fdem::ServoOscillationDetector oscillation;
  };
  void measure_and_servo();
  void schedule_next_measurement();
  void change_box(const double len_new[2]);
  void drive_cycles();
  void print_line(const std::string& text) const;
  void streaming_velocities(double move_dt);
  void set_box_velocity(bool on);
  void remove_streaming_velocities();
  bigint atoms_outside_bodies() const;
  void check_bodies_kept();
  void reneighbour_for_restart_file();

  Axis axis_[2];
  std::string stress_id_;
  class Compute* stress_ = nullptr;
  int every_ = 1;
  bool rates_restored_ = false;
  bigint last_servo_step_ = -1;
  double len0_[2] = {0.0, 0.0};  // box size when the fix was created: strain reference
  fdem::SphereBodyCentres centres_;
  // Per local atom: its velocity in the box's homogeneous field (x, y; m/s), from the box
  // move of step stream_step_ (stream_nlocal_ atoms then), and its position when the
  // velocity was added (x, y; to recognise a periodic wrap before it is removed again).
  static constexpr int kStreamValues = 4;
  double** stream_ = nullptr;
  int stream_nlocal_ = 0;
  bigint stream_step_ = -1;
  // The rates of the box lengths (m/s).
  bool box_moved_ = false;  // by this fix, or by the run its restart data comes from
  // The integrator sets every sphere's velocity from its body in final_integrate
  // (fix fdem/rigid2d): taking the streaming velocity off again in post_force is then moot.
  bool velocities_from_bodies_ = false;
  double box_rate_[2] = {0.0, 0.0};
  // The streaming velocities of the atoms came from a restart file (per-atom data), the
  // box rates with them (the record): the first step of the run uses them as they are.
  // `settings NAME VALUE ...`: what the run's outputs depend on, as the input script
  // gives them (-var names); recorded in restart files, compared on resuming.
  std::vector<std::pair<std::string, std::string>> settings_;
  bool allow_changed_settings_ = false;
  std::string changed_settings_note_;
  double target_strain_ = -1.0;  // `target_strain X`: the axial strain the run shears to
  // `y cyclic R A N FILE`: strain cycles of y at |rate| R, their rows written to FILE.
  std::optional<fdem::StrainCycles> cycles_;
  double cyclic_rate_ = 0.0;
  std::string cycles_path_;
  // An undrained monotonic path: its phase transformation and instability (post_run).
  std::optional<fdem::PathMarkerFinder> markers_;
  void check_recorded_settings(const std::string& recorded);
  bool stream_restored_ = false;
  bool box_rate_restored_ = false;
};

}  // namespace LAMMPS_NS

#endif
#endif
