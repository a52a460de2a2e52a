#pragma once
// One knob's sweep reduced to what docs/speed_accuracy.md states about it: per knob value
// and D3, the seed mean and scatter of every result, its error against the reference
// value, the cost, the failures; and the knee, the cheapest value whose errors are shown
// equivalent to the reference within the margin (equivalence_margin.h).
#include "postproc/study/ensemble_stats.h"
#include "postproc/sweep/equivalence_margin.h"
#include "postproc/sweep/sweep_cases.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fdem::sweep {

struct SweepPoint {
  std::string value_text;
  double value = 0;
  double d3 = 0;
  int n_cases = 0, n_ok = 0;
  // Over the seeds that finished ok.
  std::map<std::string, study::SampleStats> stats;
  // Error against the reference value: the difference to the reference case of the same
  // seed (the same packing), over the seeds ok at both values. Pairing removes the
  // packing's own scatter, which at 400 grains is larger than most knobs' effects.
  // (Unpaired knobs: see summarize_sweep.)
  std::map<std::string, study::SampleStats> error;
  double cost_per_strain = 0;  // mean shear cost (CostMeasure) per unit axial strain (NaN: none ok)
  std::map<std::string, int> failures;  // status → number of seeds
  bool all_ok() const { return n_cases > 0 && n_ok == n_cases; }
};

// What a value costs: the shear's wall seconds on an idle machine, or its steps, the
// measure for a knob that changes only the number of steps (dt_safety, rate) when the
// cases ran at different times or on different machines, whose wall times drift apart
// by more than the knob's effect.
enum class CostMeasure { wall_seconds, steps };
const char* cost_unit(CostMeasure measure);  // "s" or "steps"

// Points ordered by D3 (descending: clumps first), then by value ascending. `strain`: the
// axial strain the cases were sheared to; the cost is `measure` per unit strain. `paired` false for a knob whose values do not
// share packings (n_grains: seed k of 400 and of 8000 grains are different samples): the
// error is then the difference of the seed means, its se sqrt(se² + se_ref²). Throws
// std::invalid_argument if the reference value has no case.
std::vector<SweepPoint> summarize_sweep(const std::vector<SweepCase>& cases, double reference, double strain,
                                        bool paired = true, CostMeasure measure = CostMeasure::wall_seconds);

// How an error compares with the margin (equivalence_margin.h), by its 95 % t-interval
// over the paired seeds: equivalent (the interval lies inside ±margin: the setting is
// shown not to matter), beyond (the interval lies wholly outside ±margin: a real effect
// that matters), not resolved (neither: more seeds are needed, seeds_needed says how
// many). The point estimate alone never decides: a mean inside the margin with a wide
// interval is not resolved.
enum class ErrorVerdict { equivalent, beyond, not_resolved };
ErrorVerdict error_verdict(const study::SampleStats& error, double margin);
const char* verdict_name(ErrorVerdict v);

// The seeds (paired) at which an error of this mean and sd would be shown equivalent,
// i.e. the smallest n with |mean| + t_{0.975, n−1} · sd/√n < margin, counted up to
// kMostSeedsCounted (kMostSeedsCounted + 1: more than that, i.e. never in practice);
// nullopt if |mean| ≥ margin (no number of seeds shows it) or the error has fewer than 2
// seeds (no sd).
constexpr int kMostSeedsCounted = 1000;
std::optional<int> seeds_needed(const study::SampleStats& error, double margin);

struct Knee {
  std::optional<std::string> value_text;  // nullopt: no value qualifies
  double cost = 0;                        // summed over D3
  std::vector<std::string> rejected;      // "VALUE: why" for every value that does not qualify
};

// The cheapest value (cost summed over D3) at which, for every D3, every seed finished ok
// and the peak and post-peak q/p errors are equivalent within the margin. The reference
// value (errors exactly 0 on ≥ 2 seeds) always qualifies. Each rejected value says which
// error is beyond or not resolved, and how many seeds would resolve it.
Knee find_knee(const std::vector<SweepPoint>& points, const Margin& margin);

// What becomes of the default: it moves to the knee when the knee is cheaper by at least
// kMinSpeedup, or when the default itself is shown wrong (a failed seed, or an error
// beyond the margin); else it stays. Below kMinSpeedup a knee is not "cheaper": the
// machine's speed drifts by ±15 % between cases, so a smaller gain cannot be told from
// the drift.
constexpr double kMinSpeedup = 1.2;
struct DefaultDecision {
  bool moves = false;
  std::string reason;
};
DefaultDecision decide_default(const std::vector<SweepPoint>& points, const Margin& margin, const Knee& knee,
                               double default_value);

}  // namespace fdem::sweep
