#pragma once
// Strain-controlled cycles of a cyclic biaxial test (docs/loading_paths.md "Cyclic"): the
// axial strain runs 0 → +A → −A → 0 per cycle, the direction turning when it reaches ±A,
// and each closed cycle gives one row: its q–ε_a loop (core/hysteresis_loop.h), the drop
// of p since the start (at constant volume the excess pore-pressure equivalent) and ε_v.
// LIGGGHTS-free: fix fdem/biaxial drives it.
#include "core/hysteresis_loop.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace fdem {

struct CycleRow {
  int cycle = 0;            // 1-based
  std::int64_t step = 0;    // the step at which the strain came back through 0
  double p = 0.0;           // mean stress then (Pa)
  double excess_pore_pressure = 0.0;  // Δu = p0 − p, p0 the mean stress at the start
  double eps_v = 0.0;       // volumetric strain then (compression positive)
  HysteresisLoop loop;      // of q = (σ_axial − σ_lateral)/2 against ε_a over the cycle
};

class StrainCycles {
 public:
  // amplitude A in (0, 1), cycles >= 1: throws std::invalid_argument naming the value.
  StrainCycles(double amplitude, int cycles);
  // +1: the axial strain grows (compression), −1: it falls (extension), 0: all cycles done.
  int direction() const { return direction_; }
  // A stress sample of the current state (axial strain, p, q): a point of the loop.
  void add_sample(double eps_a, double p, double q);
  // The axial strain the box has reached: turns the direction at ±A, and closes a cycle
  // when the strain comes back through 0 from −A (returns true; row() is then its row).
  bool strain_reached(double eps_a, std::int64_t step, double eps_v);
  const CycleRow& row() const { return row_; }
  const std::vector<CycleRow>& rows() const { return rows_; }
  int cycles() const { return cycles_; }
  double amplitude() const { return amplitude_; }

 private:
  double amplitude_;
  int cycles_;
  int direction_ = +1;
  bool reached_minimum_ = false;
  bool have_p0_ = false;
  double p0_ = 0.0, p_ = 0.0;
  std::vector<Eigen::Vector2d> loop_;  // (ε_a, q) of the open cycle
  CycleRow row_;
  std::vector<CycleRow> rows_;
};

// The rows as CSV text: a header, then one line per cycle (docs/formats.md "cycles.csv").
std::string cycles_csv(const std::vector<CycleRow>& rows);

}  // namespace fdem
