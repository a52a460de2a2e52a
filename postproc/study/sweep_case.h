#pragma once
// One case of the speed×accuracy sweep (bench/speed_accuracy.sh, docs/speed_accuracy.md):
// a modelling knob at one value on one sample, sheared on 1 rank (the knob ranks: on
// that many, under mpirun); its row of
// results/speed_accuracy/KNOB.csv (steps, the shear's wall time on an otherwise idle
// machine, the results by fdem_metrics, and a status: ok, or what failed, by kind).
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fdem::study {

// A knob of the sweep: its values (the default first, then the sweep) and its reference,
// the finest (most expensive) value.
struct SweepKnob {
  std::string name;
  std::vector<std::string> values;
  std::string reference;
};

// The knobs: circles (ODEC d_min × r0), dt_safety, rate (inertial number), n_grains,
// servo_gain, damping_shear, skin, integrator (2 = rigid2d, 3 = multisphere), ranks
// (MPI ranks of an 8000-grain case: LIGGGHTS's domain decomposition against 1 rank). Throws
// std::invalid_argument "unknown knob 'X'".
const SweepKnob& sweep_knob(const std::string& name);

// What a knob's value changes: the grains, the packing's ODEC d_min, and the in.biaxial
// settings (the study's strain rate of I = 6.7e-4 unless the knob sets it).
struct SweepSettings {
  std::string n_grains, d_min = "0.015";
  int ranks = 1;
  std::vector<std::pair<std::string, std::string>> vars;
};
SweepSettings sweep_settings(const std::string& knob, const std::string& value, const std::string& n_grains);

// The status of a case whose packing failed, from fourier_gen's output: "refused: too few
// circles" (the generator cannot keep the shape), else "pack failed: " and its first error.
std::string pack_failure_status(const std::string& pack_log);

// The status of a case whose solver failed, from the first LIGGGHTS ERROR line of its
// log or screen ("" if none: killed or timed out), named by its kind.
std::string solver_failure_status(const std::string& first_error);

// The last "Loop time of T on P procs for N steps ..." line of a LIGGGHTS log: T and N
// as written.
struct LoopTime {
  std::string seconds, steps;
};
std::optional<LoopTime> last_loop_time(const std::string& log_text);

// A number as awk's `print` writes it: an integer as one, else "%.6g".
std::string awk_print(double v);

// Whether the CSV text has the row of that case (knob, value, d3, seed, grains; numbers
// compared as numbers, as awk does).
bool sweep_csv_has_case(const std::string& csv_text, const std::vector<std::string>& key);

// Runs the case KNOB VALUE on the D3 = `d3` sample of seed `seed` into
// OUT/KNOB/VALUE/d3_D3_seedS (the packing, shared by the cases that need it, under
// OUT/packings/ behind a lock) and appends its row to CSV_DIR/KNOB.csv under a lock;
// skipped if the case folder has its ROW or the CSV has the case already.
struct SweepCase {
  std::string source_dir, build, out, csv_dir, knob, value, d3, seed, n_grains, target;
};
void run_sweep_case(const SweepCase& c);

}  // namespace fdem::study
