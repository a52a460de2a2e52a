#include "core/strain_cycles.h"

#include <fmt/format.h>

#include <stdexcept>

namespace fdem {

StrainCycles::StrainCycles(double amplitude, int cycles) : amplitude_(amplitude), cycles_(cycles) {
  if (!(amplitude > 0.0 && amplitude < 1.0))
    throw std::invalid_argument(fmt::format("cyclic strain amplitude {} must be in (0, 1)", amplitude));
  if (cycles < 1) throw std::invalid_argument(fmt::format("number of cycles {} must be >= 1", cycles));
}

void StrainCycles::add_sample(double eps_a, double p, double q) {
  if (direction_ == 0) return;
  if (!have_p0_) {
    have_p0_ = true;
    p0_ = p;
  }
  p_ = p;
  loop_.emplace_back(eps_a, q);
}

bool StrainCycles::strain_reached(double eps_a, std::int64_t step, double eps_v) {
  if (direction_ == +1 && !reached_minimum_ && eps_a >= amplitude_) direction_ = -1;
  else if (direction_ == -1 && eps_a <= -amplitude_) {
    direction_ = +1;
    reached_minimum_ = true;
  } else if (direction_ == +1 && reached_minimum_ && eps_a >= 0.0) {
    row_.cycle = static_cast<int>(rows_.size()) + 1;
    row_.step = step;
    row_.p = p_;
    row_.excess_pore_pressure = p0_ - p_;
    row_.eps_v = eps_v;
    row_.loop = hysteresis_loop(loop_);
    rows_.push_back(row_);
    // The next loop starts where this one closed.
    loop_.erase(loop_.begin(), loop_.end() - 1);
    reached_minimum_ = false;
    if (row_.cycle == cycles_) direction_ = 0;
    return true;
  }
  return false;
}

std::string cycles_csv(const std::vector<CycleRow>& rows) {
  std::string text =
      "cycle,step,eps_a_min,eps_a_max,q_min,q_max,p,excess_pore_pressure,eps_v,"
      "dissipated_energy,stored_energy,damping_ratio\n";
  for (const CycleRow& r : rows)
    text += fmt::format("{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n",
                        r.cycle, r.step, r.loop.strain_min, r.loop.strain_max, r.loop.stress_min,
                        r.loop.stress_max, r.p, r.excess_pore_pressure, r.eps_v, r.loop.dissipated,
                        r.loop.stored, r.loop.damping_ratio);
  return text;
}

}  // namespace fdem
