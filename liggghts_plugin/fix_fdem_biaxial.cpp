#include "liggghts_plugin/fix_fdem_biaxial.h"

#include "core/cell_strain.h"
#include "core/periodic.h"
#include "liggghts_plugin/style_timer.h"

#include "core/atomic_file.h"
#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/call_core.h"
#include "liggghts_plugin/liggghts_internals.h"
#include "liggghts_plugin/compute_fdem_stress.h"
#include "liggghts_plugin/compute_fdem_stress_virial.h"
#include "liggghts_plugin/fix_fdem_restart.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "update.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/biaxial";
// The servo reads σxx, σyy from either compute at the same positions.
static_assert(int{ComputeFdemStress::SXX} == int{ComputeFdemStressVirial::SXX} &&
              int{ComputeFdemStress::SYY} == int{ComputeFdemStressVirial::SYY});
}

// fix ID group fdem/biaxial stress CID x (stress S | erate R | undrained)
//     y (stress S | erate R | undrained | cyclic R A N FILE)
//     [every N] [gain G] [max_rate R] [loose_rate R] [integral_time T] [target_strain E]
//     [markers_tolerance T] [allow_changed_settings 0|1]
//     [settings NAME VALUE [NAME VALUE ...]]  (last)
FixFdemBiaxial::FixFdemBiaxial(LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg), centres_(lmp, kStyle) {
  double gain = 10.0, max_rate = 0.1, loose_rate = 0.0, integral_time = 0.0,
         markers_tolerance = 0.02;
  bool have_axis[2] = {false, false};
  const auto fail = [&](const std::string& why) {
    error->all(FLERR, fmt::format("Illegal {} command: {}", kStyle, why).c_str());
  };
  for (int iarg = 3; iarg < narg; ++iarg) {
    const std::string key = arg[iarg];
    const auto value = [&](int k) -> const char* {
      if (iarg + k >= narg) fail("'" + key + "' needs more values");
      return arg[iarg + k];
    };
    if (key == "x" || key == "y") {
      const int a = key == "x" ? 0 : 1;
      const std::string mode = value(1);
      // An axis given again takes its last mode.
      axis_[a].stress_controlled = axis_[a].undrained = false;
      if (a == 1) cycles_.reset();
      if (mode == "stress") {
        axis_[a].stress_controlled = true;
        axis_[a].settings.target = force->numeric(FLERR, const_cast<char*>(value(2)));
        if (!(axis_[a].settings.target > 0.0)) fail("target stress of " + key + " must be > 0");
      } else if (mode == "erate") {
        axis_[a].rate = force->numeric(FLERR, const_cast<char*>(value(2)));
      } else if (mode == "undrained") {
        axis_[a].undrained = true;
        --iarg;  // no value
      } else if (mode == "cyclic" && a == 1) {
        cyclic_rate_ = force->numeric(FLERR, const_cast<char*>(value(2)));
        const double amplitude = force->numeric(FLERR, const_cast<char*>(value(3)));
        const int cycles = force->inumeric(FLERR, const_cast<char*>(value(4)));
        cycles_path_ = value(5);
        if (!(cyclic_rate_ > 0.0))
          fail(fmt::format("y cyclic: the strain rate {} must be > 0 (its sign turns at the amplitude)",
                           cyclic_rate_));
        fdem::call_core(lmp, FLERR, fdem::FailingRanks::kAll,
                        fmt::format("Illegal {} command: y cyclic", kStyle),
                        [&] { cycles_.emplace(amplitude, cycles); });
        iarg += 3;
      } else if (mode == "cyclic") {
        fail("axis x: cyclic is for the axial axis y only");
      } else {
        fail("axis " + key + ": expected 'stress S', 'erate R', 'undrained'" +
             std::string(a == 1 ? " or 'cyclic R A N FILE'" : "") + ", got '" + mode + "'");
      }
      have_axis[a] = true;
      iarg += 2;
    } else if (key == "stress") {
      stress_id_ = value(1);
      ++iarg;
    } else if (key == "every") {
      every_ = force->inumeric(FLERR, const_cast<char*>(value(1)));
      if (every_ < 1) fail("every must be >= 1");
      ++iarg;
    } else if (key == "gain") {
      gain = force->numeric(FLERR, const_cast<char*>(value(1)));
      ++iarg;
    } else if (key == "integral_time") {
      integral_time = force->numeric(FLERR, const_cast<char*>(value(1)));
      if (integral_time < 0.0) fail("integral_time must be >= 0");
      ++iarg;
    } else if (key == "max_rate") {
      max_rate = force->numeric(FLERR, const_cast<char*>(value(1)));
      ++iarg;
    } else if (key == "loose_rate") {
      loose_rate = force->numeric(FLERR, const_cast<char*>(value(1)));
      if (loose_rate < 0.0) fail(fmt::format("loose_rate {} must be >= 0", loose_rate));
      ++iarg;
    } else if (key == "markers_tolerance") {
      markers_tolerance = force->numeric(FLERR, const_cast<char*>(value(1)));
      if (!(markers_tolerance > 0.0))
        fail(fmt::format("markers_tolerance {} must be > 0", markers_tolerance));
      ++iarg;
    } else if (key == "target_strain") {
      target_strain_ = force->numeric(FLERR, const_cast<char*>(value(1)));
      ++iarg;
    } else if (key == "allow_changed_settings") {
      const std::string v = value(1);
      if (v != "0" && v != "1") fail("allow_changed_settings must be 0 or 1, got '" + v + "'");
      allow_changed_settings_ = v == "1";
      ++iarg;
    } else if (key == "settings") {
      if ((narg - iarg - 1) % 2 != 0 || narg - iarg - 1 < 2)
        fail("'settings' needs NAME VALUE pairs up to the end of the command");
      for (int k = iarg + 1; k + 1 < narg; k += 2) {
        const std::string name = arg[k], val = arg[k + 1];
        if (name.find_first_of(" \t\n=") != std::string::npos || val.find('\n') != std::string::npos)
          fail("setting '" + name + "': names and values must be one word");
        settings_.emplace_back(name, val);
      }
      iarg = narg;
    } else {
      fail("unknown keyword '" + key + "'");
    }
  }
  if (!have_axis[0] || !have_axis[1]) fail("both 'x' and 'y' must be given");
  // The undrained axis follows the other one: that one must move by itself.
  if (axis_[0].undrained && axis_[1].undrained)
    fail("x undrained and y undrained: one axis keeps the area for the other, which must be "
         "stress-, strain-rate- or cycle-controlled");
  // Monotonic undrained loading: its phase transformation and instability are marked.
  if ((axis_[0].undrained || axis_[1].undrained) && !cycles_) markers_.emplace(markers_tolerance);
  if (cycles_ && comm->me == 0)
    fdem::call_core(lmp, FLERR, fdem::FailingRanks::kOne, fmt::format("{}: y cyclic", kStyle),
                    [&] { fdem::check_output_file(cycles_path_); });
  if (stress_id_.empty())
    fail("'stress CID' (a compute fdem/stress or fdem/stress/virial) is required");
  if (!(gain > 0.0) || !(max_rate > 0.0)) fail("gain and max_rate must be > 0");
  for (Axis& a : axis_) {
    a.settings.gain = gain;
    a.settings.max_rate = max_rate;
    a.settings.loose_rate = loose_rate;
    a.settings.integral_time = integral_time;
    a.servo = fdem::StressServo(a.settings);
  }
  len0_[0] = domain->xprd;
  len0_[1] = domain->yprd;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  box_change_size = 1;
  restart_global = 1;
  restart_peratom = 1;
  vector_flag = 1;
  size_vector = 7;
  global_freq = 1;
  extvector = 0;
}

FixFdemBiaxial::~FixFdemBiaxial() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(stream_);
}

int FixFdemBiaxial::setmask() { return POST_INTEGRATE | POST_FORCE | END_OF_STEP; }

void FixFdemBiaxial::grow_arrays(int nmax) {
  memory->grow(stream_, nmax, kStreamValues, "fdem/biaxial:stream");
}

void FixFdemBiaxial::copy_arrays(int i, int j, int) {
  for (int k = 0; k < kStreamValues; ++k) stream_[j][k] = stream_[i][k];
}

int FixFdemBiaxial::pack_exchange(int i, double* buf) {
  for (int k = 0; k < kStreamValues; ++k) buf[k] = stream_[i][k];
  return kStreamValues;
}

int FixFdemBiaxial::unpack_exchange(int nlocal, double* buf) {
  for (int k = 0; k < kStreamValues; ++k) stream_[nlocal][k] = buf[k];
  return kStreamValues;
}

// LAMMPS's per-atom restart layout: the count of values (itself included) first, then
// the streaming velocity (x, y).
int FixFdemBiaxial::pack_restart(int i, double* buf) {
  buf[0] = 3;
  buf[1] = stream_[i][0];
  buf[2] = stream_[i][1];
  return 3;
}

void FixFdemBiaxial::unpack_restart(int nlocal, int nth) {
  double** extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  stream_[nlocal][0] = extra[nlocal][m + 1];
  stream_[nlocal][1] = extra[nlocal][m + 2];
  stream_restored_ = true;
}

int FixFdemBiaxial::size_restart(int) { return 3; }
int FixFdemBiaxial::maxsize_restart() { return 3; }

void FixFdemBiaxial::init() {
  stress_ = modify->find_compute_id(stress_id_.c_str());
  if (!stress_ || (std::strcmp(stress_->style, "fdem/stress") != 0 &&
                   std::strcmp(stress_->style, "fdem/stress/virial") != 0))
    error->all(FLERR, fmt::format("{}: '{}' is not a compute fdem/stress or fdem/stress/virial", kStyle,
                                  stress_id_).c_str());
  if (domain->triclinic || !domain->xperiodic || !domain->yperiodic)
    error->all(FLERR, fmt::format("{}: needs an orthogonal box periodic in x and y",
                                  kStyle).c_str());
  const fdem::BodyView bodies(lmp, kStyle);
  if (modify->n_fixes_style("fdem/biaxial") > 1)
    error->all(FLERR, fmt::format("{}: only one fix fdem/biaxial may control the box",
                                  kStyle).c_str());
  velocities_from_bodies_ = bodies->final_integrate_sets_sphere_velocities();
  // Ghost images across a periodic boundary must move with the box (the box-length rate
  // h_rate added to an image's velocity), set again every run.
  fdem::internals::remap_image_velocities(lmp, groupbit);
  set_box_velocity(false);
  bodies->check_long_run(kStyle);
}

void FixFdemBiaxial::setup(int) {
  // Images across a boundary get the box rate (deform_vremap): a sphere outside every
  // body would carry no streaming velocity to match it.
  // After the fix has moved the box, atoms outside bodies are bodies fix multisphere lost
  // in the previous run (check_bodies_kept says why); before, they were never in one.
  if (box_moved_) {
    check_bodies_kept();
  } else if (const bigint loose = atoms_outside_bodies(); loose > 0) {
    error->all(FLERR, fmt::format("{}: {} atoms belong to no body (insert the "
                                  "sample with fdem/insert)", kStyle, loose).c_str());
  }

  // A restarted run continues with the rates the original run was using, so that the
  // result does not depend on where it was interrupted. compute fdem/stress/virial can
  // only be read on steps for which the pair virial was requested beforehand: the first
  // evaluation then waits for the next servo step.
  const bool readable = !stress_->pressflag || update->vflag_global == update->ntimestep;
  if (!rates_restored_ && readable) measure_and_servo();
  else schedule_next_measurement();
  rates_restored_ = false;
  // The body forces of a restart file, before any other style's setup reads them (the
  // first row of fix fdem/csv: the unbalanced-force ratio).
  FixFdemRestart::restore_forces_now(lmp);
  // A restart file of this fix's run holds the streaming velocities the interrupted run
  // would have added in the next step, and the box rates: used as they are.
  // (The record is on every rank; the per-atom data come with every atom of the file.)
  if (box_rate_restored_) {
    if (atom->nlocal > 0 && !stream_restored_)
      error->one(FLERR, fmt::format("{} {}: the restart file holds the box rates but not the "
                                    "streaming velocities of the atoms", kStyle, id).c_str());
    stream_restored_ = box_rate_restored_ = false;
    stream_step_ = update->ntimestep;
    stream_nlocal_ = atom->nlocal;
    return;
  }
  stream_restored_ = box_rate_restored_ = false;
  // Setup has re-sorted and exchanged the atoms: the streaming velocities of the first
  // step follow from the current centres and rates (those of the last box move, of the
  // previous run or of the run a restart file ends). Before the fix has ever moved the
  // box there was no such move.
  centres_.update(false);
  streaming_velocities(0.0);
  for (int d = 0; d < 2; ++d) {
    // The last move, made with these rates, scaled centres and box by s = 1 + rate·dt:
    // its velocities were those of the centres before it, rate·(c' + kL' − lo)/s.
    // Before the fix has moved the box, there was no motion.
    const double scale = box_moved_ ? 1.0 / (1.0 + axis_[d].rate * update->dt) : 0.0;
    for (int i = 0; i < atom->nlocal; ++i) stream_[i][d] *= scale;
    box_rate_[d] *= scale;
  }
}

// Servo steps are the multiples of `every`; the stress compute must know them in advance
// (Modify::addstep_compute would skip a compute not invoked on this step).
void FixFdemBiaxial::schedule_next_measurement() {
  stress_->addstep((update->ntimestep / every_ + 1) * every_);
}

void FixFdemBiaxial::measure_and_servo() {
  modify->clearstep_compute();
  stress_->compute_vector();
  schedule_next_measurement();
  axis_[0].sigma = stress_->vector[ComputeFdemStress::SXX - 1];
  axis_[1].sigma = stress_->vector[ComputeFdemStress::SYY - 1];
  for (int d = 0; d < 2; ++d)
    if (!std::isfinite(axis_[d].sigma))
      error->all(FLERR, fmt::format("{}: sigma_{} is {} at step {}: the integration has "
                                    "diverged (time step {} s; lower dt_safety)", kStyle,
                                    d ? "yy" : "xx", axis_[d].sigma, update->ntimestep,
                                    update->dt).c_str());
  if (cycles_ || markers_) {
    const double eps_a = fdem::cell_strain(domain->xprd, domain->yprd, len0_[0], len0_[1]).axial;
    const double p = 0.5 * (axis_[0].sigma + axis_[1].sigma), q = 0.5 * (axis_[1].sigma - axis_[0].sigma);
    if (cycles_) cycles_->add_sample(eps_a, p, q);
    if (markers_) markers_->add({eps_a, p, q});
  }
  const bigint since = last_servo_step_ < 0 ? 0 : update->ntimestep - last_servo_step_;
  last_servo_step_ = update->ntimestep;
  for (int d = 0; d < 2; ++d) {
    Axis& a = axis_[d];
    if (!a.stress_controlled) continue;
    a.rate = a.servo.update(a.sigma, since * update->dt);
    if (a.oscillation.add(a.sigma / a.settings.target - 1.0)) {
      const fdem::OscillationLimits limits;
      error->all(FLERR, fmt::format(
          "{}: the servo of sigma_{} oscillates at step {}: over its last {} evaluations the "
          "stress crossed the target {} Pa at least {:.0f} % of the time, by {:.1f} % of it "
          "(median); gain {} 1/s, max_rate {} 1/s, every {} steps: lower the gain "
          "(servo_gain, servo_gain_shear) or the rate limit", kStyle, d ? "yy" : "xx",
          update->ntimestep, limits.window, a.settings.target, 100 * limits.min_sign_changes,
          100 * a.oscillation.amplitude(), a.settings.gain, a.settings.max_rate,
          every_).c_str());
    }
  }
}

bigint FixFdemBiaxial::atoms_outside_bodies() const {
  const int* body = fdem::BodyView(lmp, kStyle)->atom_body_ids();
  bigint loose_local = 0, loose = 0;
  for (int i = 0; i < atom->nlocal; ++i) loose_local += body[i] < 0;
  MPI_Allreduce(&loose_local, &loose, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return loose;
}

// Fix multisphere drops a body whose spheres it cannot find near its centre any more:
// that happens when an unstable integration throws spheres across a neighbour-list skin
// between two rebuilds. The spheres then stay as loose atoms and the run would go on with
// grains missing, so the loss is caught at the next rebuild.
void FixFdemBiaxial::check_bodies_kept() {
  const bigint loose = atoms_outside_bodies();
  if (loose > 0)
    error->all(FLERR, fmt::format("{}: fix multisphere lost the bodies of {} spheres by step "
                                  "{}: the integration is unstable (time step {} s; lower "
                                  "dt_safety, or check that no body moves faster than the "
                                  "neighbour skin per rebuild)", kStyle, loose,
                                  update->ntimestep, update->dt).c_str());
}

// The stress is measured before the box moves, on the state whose contact forces this
// step computed (positions, centres and forces of one configuration), and the new rate
// moves the box at once. A run resumed from the restart of step n continues with the
// rates the original run had after step n, so it measures what the original measured.
void FixFdemBiaxial::end_of_step() {
  const fdem::ScopedStyleTime timer(kStyle);
  if (update->ntimestep % every_ == 0) measure_and_servo();
  if (neighbor->ago == 0) check_bodies_kept();
  if (cycles_) drive_cycles();
  const double dt = update->dt;
  const double len[2] = {domain->xprd, domain->yprd};
  double len_new[2] = {len[0] * (1.0 + axis_[0].rate * dt), len[1] * (1.0 + axis_[1].rate * dt)};
  // Undrained: the length that gives the reference area exactly, not through a rate, so
  // that ε_v stays at round-off however long the run; its rate is the one of that move.
  for (int d = 0; d < 2; ++d)
    if (axis_[d].undrained) {
      len_new[d] = len0_[0] * len0_[1] / len_new[1 - d];
      axis_[d].rate = (len_new[d] / len[d] - 1.0) / dt;
    }
  change_box(len_new);
  if (FixFdemRestart::writes_now(lmp)) reneighbour_for_restart_file();
}

// The strain the box has reached turns the cycles, and y's rate follows their direction
// (compression: Ly shrinks). A closed cycle's row goes to the screen and, with the rows
// before it, to the cycles file (written whole each time, through a temporary file).
void FixFdemBiaxial::drive_cycles() {
  const fdem::CellStrain e = fdem::cell_strain(domain->xprd, domain->yprd, len0_[0], len0_[1]);
  // A cycle of fewer than 3 stress evaluations has no loop (every N too large for A/R).
  const bool closed = fdem::call_core(
      lmp, FLERR, fdem::FailingRanks::kAll, fmt::format("{}: y cyclic", kStyle),
      [&] { return cycles_->strain_reached(e.axial, update->ntimestep, e.volumetric); });
  if (closed) {
    const fdem::CycleRow& r = cycles_->row();
    print_line(fmt::format("fdem: cycle {} of {} at step {}: excess pore pressure {:.6g} Pa "
                           "(p {:.6g} Pa), eps_v {:.6g}, damping ratio {:.6g}\n", r.cycle,
                           cycles_->cycles(), r.step, r.excess_pore_pressure, r.p, r.eps_v,
                           r.loop.damping_ratio));
    const std::string text = fdem::cycles_csv(cycles_->rows());
    if (comm->me == 0)
      fdem::call_core(lmp, FLERR, fdem::FailingRanks::kOne, fmt::format("{}: cycles file", kStyle), [&] {
        fdem::write_file_atomically(cycles_path_, [&](std::ostream& os) { os << text; });
      });
  }
  axis_[1].rate = -cyclic_rate_ * cycles_->direction();
}

void FixFdemBiaxial::print_line(const std::string& text) const {
  if (comm->me != 0) return;
  if (screen) std::fputs(text.c_str(), screen);
  if (logfile) std::fputs(text.c_str(), logfile);
}

// The marked points of an undrained path so far (docs/loading_paths.md "Undrained").
void FixFdemBiaxial::post_run() {
  if (!markers_) return;
  const auto point = [](const std::optional<fdem::PathPoint>& m) {
    return m ? fmt::format("eps_a {:.6g} p {:.6g} Pa q {:.6g} Pa", m->eps_a, m->p, m->q)
             : std::string("not reached");
  };
  print_line(fmt::format("fdem: undrained path: phase transformation {}; instability {}\n",
                         point(markers_->markers().phase_transformation),
                         point(markers_->markers().instability)));
}

// The end of this step goes into a restart file: the atoms are re-neighboured now as the
// resumed run's setup will re-neighbour them (FixFdemRestart), before this step's outputs.
// The wrap into the box moves a sphere by k box lengths: its streaming velocity for the
// next step is then that of its new image, u − k·h_rate, as the periodic wrap of a
// re-neighbouring inside a step gives it (remove_streaming_velocities).
void FixFdemBiaxial::reneighbour_for_restart_file() {
  double** x = atom->x;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int d = 0; d < 2; ++d) stream_[i][2 + d] = x[i][d];
  FixFdemRestart::reneighbour_as_a_resumed_run_will(lmp);
  x = atom->x;
  const double len[2] = {domain->xprd, domain->yprd};
  for (int i = 0; i < atom->nlocal; ++i)
    for (int d = 0; d < 2; ++d)
      stream_[i][d] -= fdem::periods_in(stream_[i][2 + d] - x[i][d], len[d]) * box_rate_[d];
  stream_nlocal_ = atom->nlocal;
}

// The homogeneous velocity field of the box motion, u(c) = rate ⊙ (c − lo), at each local
// sphere's body centre c, taken in the periodic image nearest the sphere: a sphere sits
// k box lengths from its body's frame, x = c + R·d + k L (|R·d| is far below L/2), so its
// streaming velocity is rate ⊙ (c + k L − lo). An image of the sphere one box length away
// then streams with u + rate·L = u + h_rate, which is what deform_vremap gives it. The
// body moves rigidly, so every sphere of it streams with the field at the body centre
// (not at the sphere): the remap moves centres affinely and spheres rigidly with them.
// Needs centres_ up to date. With move_dt > 0 each sphere is also moved by u·move_dt in
// the same pass (the box move).
void FixFdemBiaxial::streaming_velocities(double move_dt) {
  const int* body = fdem::BodyView(lmp, kStyle)->atom_body_ids();
  const double lo[2] = {domain->boxlo[0], domain->boxlo[1]};
  const double len[2] = {domain->xprd, domain->yprd};
  const double rate[2] = {axis_[0].rate, axis_[1].rate};
  const int n = atom->nlocal;
  // Contiguous rows (memory->create), as in post_integrate.
  double* const x = n > 0 ? atom->x[0] : nullptr;
  double* const stream = n > 0 ? stream_[0] : nullptr;
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
    double* const s = stream + kStreamValues * i;
    s[0] = s[1] = 0.0;
    if (body[i] < 0) continue;
    const Eigen::Vector2d c = centres_.centre(static_cast<int>(i));
    for (int d = 0; d < 2; ++d) {
      const double k = fdem::periods_in(x[3 * i + d] - c[d], len[d]);
      const double u = rate[d] * (c[d] + k * len[d] - lo[d]);
      s[d] = u;
      x[3 * i + d] += u * move_dt;
    }
  }
  box_rate_[0] = rate[0] * len[0];
  box_rate_[1] = rate[1] * len[1];
  stream_step_ = update->ntimestep;
  stream_nlocal_ = atom->nlocal;
}

// The contact forces of a step see the relative velocity of the two spheres. The affine
// remap at the end of the previous step moved every sphere by stream_·dt without touching
// its velocity, so that motion is added here to the (peculiar) velocities the integrator
// has just set, for the force computation only: the tangential springs and the dashpots
// then see the whole relative motion, ε̇·(c_q − c_p) included, and periodic images get
// the box rate. post_force removes it again, so body velocities stay peculiar.
void FixFdemBiaxial::post_integrate() {
  const fdem::ScopedStyleTime timer(kStyle);
  if (stream_step_ != update->ntimestep - 1 || stream_nlocal_ != atom->nlocal)
    error->one(FLERR, fmt::format("{}: streaming velocities of step {} missing at step {} "
                                  "({} values for {} local atoms)", kStyle, stream_step_,
                                  update->ntimestep, stream_nlocal_, atom->nlocal).c_str());
  const int n = atom->nlocal;
  if (n > 0) {
    // Contiguous rows (memory->create): one load per value instead of a row pointer and
    // the value. The positions are kept only for remove_streaming_velocities, which an
    // integrator that sets the sphere velocities from the bodies does not need.
    double* const v = atom->v[0];
    const double* const x = atom->x[0];
    double* const stream = stream_[0];
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
      for (int d = 0; d < 2; ++d) v[3 * i + d] += stream[kStreamValues * i + d];
    if (!velocities_from_bodies_)
      for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
        for (int d = 0; d < 2; ++d) stream[kStreamValues * i + 2 + d] = x[3 * i + d];
  }
  set_box_velocity(true);
}

// Images get the box rate only while this step's contact forces are computed: at any
// other time (fix multisphere's own communication, contact gathers of the computes,
// output) sphere velocities are the bodies' peculiar ones, and so must their images' be.
// With fix fdem/rigid2d no style reads a sphere velocity between this hook and the
// integrator's final_integrate, which sets them all from the bodies: the pass that takes
// the streaming velocities off is skipped (the same bits, PluginContactLoop and the
// rigid2d tests).
void FixFdemBiaxial::post_force(int) {
  const fdem::ScopedStyleTime timer(kStyle);
  if (!velocities_from_bodies_) remove_streaming_velocities();
  set_box_velocity(false);
}

// A plain sphere's velocity is its body's: the streaming velocity added in post_integrate
// is taken off again before the integrator's closing half kick. (Fix multisphere sets its
// spheres' velocities from the bodies in its final_integrate, so for clumps this only keeps
// the sphere velocities of the step's outputs peculiar too.) The re-neighbouring between
// the two hooks may have sorted the atoms or sent them to other ranks, which stream_
// follows (pack_exchange), and wrapped them through a periodic boundary, which subtracted
// (or added) the box rate from the velocity (deform_vremap): the wrap is the one change of
// position in between, k box lengths.
void FixFdemBiaxial::remove_streaming_velocities() {
  double **v = atom->v, **x = atom->x;
  const double len[2] = {domain->xprd, domain->yprd};
  for (int i = 0; i < atom->nlocal; ++i)
    for (int d = 0; d < 2; ++d) {
      const double k = fdem::periods_in(stream_[i][2 + d] - x[i][d], len[d]);
      v[i][d] -= stream_[i][d] - k * box_rate_[d];
    }
}

void FixFdemBiaxial::set_box_velocity(bool on) {
  for (double& h : domain->h_rate) h = 0.0;
  if (on) {
    domain->h_rate[0] = box_rate_[0];
    domain->h_rate[1] = box_rate_[1];
  }
}

void FixFdemBiaxial::change_box(const double len_new[2]) {
  const double lo[2] = {domain->boxlo[0], domain->boxlo[1]};
  const double len[2] = {domain->xprd, domain->yprd};
  // Each sphere's body centre before the centres move (a local sphere's body may be
  // owned by another rank), and from it the motion the remap gives every sphere. The
  // spheres are moved now to where fix multisphere will put them, so that this step's
  // outputs (stress, dumps, restart files) see the configuration the next step starts
  // from: a sphere keeps its offset from its body, x' = c' + R·d + k L', i.e. it moves by
  // (c + k L − lo)(s − 1) = u·dt with s − 1 = rate·dt.
  centres_.update(false);
  streaming_velocities(update->dt);

  // Body centres keep their fractional coordinates (plain spheres have just moved so).
  fdem::BodyView(lmp, kStyle)->map_centres_affinely(lo, len, len_new);
  box_moved_ = true;
  domain->boxhi[0] = lo[0] + len_new[0];
  domain->boxhi[1] = lo[1] + len_new[1];
  domain->set_global_box();
  domain->set_local_box();
  // Ghost spheres still sit where the old box put them. The next step refreshes them
  // before any force is computed; until then only this step's outputs could see them:
  // LAMMPS's own (thermo, dumps) are refreshed here, and every contact gather of the
  // project refreshes them itself (ContactGather), so the other steps skip a communication.
  if (update->ntimestep == output->next) comm->forward_comm();
}

// 1: x strain rate, 2: y strain rate (1/s), 3: σxx, 4: σyy (Pa, last servo evaluation),
// 5: largest relative error |σ/target − 1| over the stress-controlled axes,
// 6: ε_a = 1 − Ly/Ly0, 7: ε_v = 1 − Lx Ly/(Lx0 Ly0) (compression positive, box at the
// fix's creation as reference, kept across restarts).
double FixFdemBiaxial::compute_vector(int i) {
  if (i == 0) return axis_[0].rate;
  if (i == 1) return axis_[1].rate;
  if (i == 2) return axis_[0].sigma;
  if (i == 3) return axis_[1].sigma;
  if (i == 5 || i == 6) {
    const fdem::CellStrain e = fdem::cell_strain(domain->xprd, domain->yprd, len0_[0], len0_[1]);
    return i == 5 ? e.axial : e.volumetric;
  }
  double err = 0.0;
  for (const Axis& a : axis_)
    if (a.stress_controlled) err = std::max(err, std::fabs(a.sigma / a.settings.target - 1.0));
  return err;
}

// Restart data: a layout tag, the number of values, then the values in kRestartFields
// order. A file of another layout is refused rather than misread; layout 2 (before the
// box rates were recorded) is still read.
namespace {
constexpr double kRestartLayout2 = 2.0e9 + 2;  // "fdem/biaxial restart, layout 2"
constexpr double kRestartLayout = 2.0e9 + 3;   // "fdem/biaxial restart, layout 3"
enum RestartField {
  RATE_X, RATE_Y, SIGMA_X, SIGMA_Y, LEN0_X, LEN0_Y, INTEGRAL_X, INTEGRAL_Y, LAST_SERVO_STEP,
  TIME_STEP, TIME, TIME_AT_STEP, kRestartFields2,
  BOX_RATE_X = kRestartFields2, BOX_RATE_Y, STREAM_STEP, kRestartFields
};
}  // namespace

void FixFdemBiaxial::write_restart(FILE* fp) {
  double data[2 + kRestartFields];
  data[0] = kRestartLayout;
  data[1] = kRestartFields;
  double* v = data + 2;
  v[RATE_X] = axis_[0].rate;
  v[RATE_Y] = axis_[1].rate;
  v[SIGMA_X] = axis_[0].sigma;
  v[SIGMA_Y] = axis_[1].sigma;
  v[LEN0_X] = len0_[0];
  v[LEN0_Y] = len0_[1];
  v[INTEGRAL_X] = axis_[0].servo.integral();
  v[INTEGRAL_Y] = axis_[1].servo.integral();
  v[LAST_SERVO_STEP] = static_cast<double>(last_servo_step_);
  v[TIME_STEP] = update->dt;
  v[TIME] = update->get_cur_time();
  v[TIME_AT_STEP] = static_cast<double>(update->ntimestep);
  v[BOX_RATE_X] = box_rate_[0];
  v[BOX_RATE_Y] = box_rate_[1];
  v[STREAM_STEP] = static_cast<double>(stream_step_);
  // Then the settings, "NAME VALUE" lines: their length in bytes as a double, the bytes.
  std::string text;
  for (const auto& [name, value] : settings_) text += name + " " + value + "\n";
  if (comm->me == 0) {
    const double length = static_cast<double>(text.size());
    int size = static_cast<int>(sizeof(data) + sizeof(double) + text.size());
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(data, sizeof(data), 1, fp);
    fwrite(&length, sizeof(double), 1, fp);
    fwrite(text.data(), 1, text.size(), fp);
  }
}

namespace {

// "NAME VALUE" lines as pairs, in order.
std::vector<std::pair<std::string, std::string>> settings_of(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    at = end == std::string::npos ? text.size() : end + 1;
    const std::size_t space = line.find(' ');
    if (space != std::string::npos) out.emplace_back(line.substr(0, space), line.substr(space + 1));
  }
  return out;
}

// Two values of a setting agree if both are the same number (1.0 and 1, 5e-1 and 0.5) or
// the same text.
bool same_setting(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char *ea = nullptr, *eb = nullptr;
  const double x = std::strtod(a.c_str(), &ea), y = std::strtod(b.c_str(), &eb);
  return !a.empty() && !b.empty() && *ea == '\0' && *eb == '\0' && x == y;
}

}  // namespace

// The run a restart file continues must be the run it recorded: a setting given with
// another value would mix two runs in one curve. Refused, naming each setting with both
// values, unless `allow_changed_settings 1` says the change is meant; then it is printed
// and noted in the outputs (changed_settings_note).
void FixFdemBiaxial::check_recorded_settings(const std::string& recorded_text) {
  const auto recorded = settings_of(recorded_text);
  std::vector<std::string> changes;
  for (const auto& [name, given] : settings_) {
    const auto it = std::find_if(recorded.begin(), recorded.end(),
                                 [&](const auto& r) { return r.first == name; });
    if (it == recorded.end())
      changes.push_back(fmt::format("setting {}: the restart file records none, given {}", name, given));
    else if (!same_setting(it->second, given))
      changes.push_back(fmt::format("setting {}: the restart file records {}, given {}", name,
                                    it->second, given));
  }
  for (const auto& [name, was] : recorded)
    if (std::none_of(settings_.begin(), settings_.end(), [&](const auto& s) { return s.first == name; }))
      changes.push_back(fmt::format("setting {}: the restart file records {}, this run gives none",
                                    name, was));
  if (changes.empty()) return;
  std::string list;
  for (const std::string& c : changes) list += "\n  " + c;
  if (!allow_changed_settings_)
    error->all(FLERR, fmt::format("{} {}: the run resumed differs from the run the restart file "
                                  "records (its outputs would mix two runs):{}\nresume with the "
                                  "recorded values, or give -var allow_changed_settings 1 to "
                                  "change them on purpose (noted in the outputs)", kStyle, id,
                                  list).c_str());
  for (const std::string& c : changes)
    changed_settings_note_ += fmt::format("changed on resuming at step {}: {}\n",
                                          update->ntimestep, c);
  if (comm->me == 0) {
    const std::string text = fmt::format("{} {}: resuming with changed settings "
                                         "(allow_changed_settings 1):{}\n", kStyle, id, list);
    if (screen) std::fputs(text.c_str(), screen);
    if (logfile) std::fputs(text.c_str(), logfile);
  }
}

void FixFdemBiaxial::restart(char* buf) {
  const double* data = reinterpret_cast<const double*>(buf);
  const bool layout2 = data[0] == kRestartLayout2 && data[1] == kRestartFields2;
  if (!layout2 && (data[0] != kRestartLayout || data[1] != kRestartFields))
    error->all(FLERR, fmt::format("{} {}: the restart file holds fix data of another layout "
                                  "(written by another version of the plugin); resume it with "
                                  "that version", kStyle, id).c_str());
  const double* v = data + 2;
  // The record holds no cycle (the loop so far, the direction, the rows written).
  if (cycles_)
    error->all(FLERR, fmt::format("{} {}: y cyclic does not resume from a restart file (the open "
                                  "cycle's loop is not recorded): start the cycles from "
                                  "consolidated.restart", kStyle, id).c_str());
  // Only the rates of stress-controlled and undrained axes are state; prescribed rates come
  // from the (possibly changed) command of the restarted script.
  for (int a = 0; a < 2; ++a) {
    if (axis_[a].stress_controlled || axis_[a].undrained) axis_[a].rate = v[RATE_X + a];
    axis_[a].sigma = v[SIGMA_X + a];
    len0_[a] = v[LEN0_X + a];
    axis_[a].servo.set_integral(v[INTEGRAL_X + a]);
  }
  last_servo_step_ = static_cast<bigint>(v[LAST_SERVO_STEP]);
  // LAMMPS restart files do not hold the time step; the strain history depends on it, so
  // the interrupted run's step is restored exactly (a later `timestep` command still wins),
  // unless the run gives its own (a setting dt > 0: its `timestep` command came first).
  const auto dt_given = std::find_if(settings_.begin(), settings_.end(),
                                     [](const auto& s) { return s.first == "dt"; });
  if (dt_given == settings_.end() || !(std::atof(dt_given->second.c_str()) > 0.0))
    fdem::internals::set_time_step(lmp, v[TIME_STEP]);
  // ... nor the simulation time: keep the time column continuous.
  fdem::internals::set_simulation_time(lmp, v[TIME], static_cast<bigint>(v[TIME_AT_STEP]));
  // The box rates of the last move, which the streaming velocities (per-atom data) go with;
  // only if that move was the one of the file's step.
  if (!layout2 && v[STREAM_STEP] == v[TIME_AT_STEP]) {
    box_rate_[0] = v[BOX_RATE_X];
    box_rate_[1] = v[BOX_RATE_Y];
    box_rate_restored_ = true;
  }
  if (comm->me == 0 && screen)
    fprintf(screen, "%s %s: restored servo state, time and time step %.17g s\n", kStyle, id,
            v[TIME_STEP]);
  rates_restored_ = true;
  box_moved_ = true;
  // Layout 3: the settings of the run, compared with this one's; a file of layout 2
  // recorded none (nothing to compare).
  if (!layout2 && !settings_.empty()) {
    const double* after = v + kRestartFields;
    const auto length = static_cast<std::size_t>(after[0]);
    check_recorded_settings(std::string(reinterpret_cast<const char*>(after + 1), length));
  }
  // The shear goes on to target_strain: one below the strain reached is no continuation.
  if (target_strain_ >= 0.0) {
    const double eps_a = fdem::cell_strain(domain->xprd, domain->yprd, len0_[0], len0_[1]).axial;
    if (target_strain_ < eps_a)
      error->all(FLERR, fmt::format("{} {}: target_strain {} is below the restart's eps_a {:.10g}: "
                                    "the shear it records is already past it (give a target_strain "
                                    "of at least {:.10g})", kStyle, id, target_strain_, eps_a,
                                    eps_a).c_str());
  }
}
