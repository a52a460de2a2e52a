#pragma once
// One knob's sweep reduced to what docs/speed_accuracy.md states about it: per knob value
// and D3, the seed mean and scatter of every result, its error against the reference
// value, the cost, the failures; and the knee, the cheapest value whose error stays below
// half the seed scatter of a study sample.
#include "postproc/study/ensemble_stats.h"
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
  double cost_per_strain = 0;  // mean shear wall seconds per unit axial strain (NaN: none ok)
  std::map<std::string, int> failures;  // status → number of seeds
  bool all_ok() const { return n_cases > 0 && n_ok == n_cases; }
};

// Points ordered by D3 (descending: clumps first), then by value ascending. `strain`: the
// axial strain the cases were sheared to. `paired` false for a knob whose values do not
// share packings (n_grains: seed k of 400 and of 8000 grains are different samples): the
// error is then the difference of the seed means, its se sqrt(se² + se_ref²). Throws
// std::invalid_argument if the reference value has no case.
std::vector<SweepPoint> summarize_sweep(const std::vector<SweepCase>& cases, double reference, double strain,
                                        bool paired = true);

// What "small" means for an error: half the seed scatter (sd) of peak and post-peak q/p
// of a sample of the study's size, per D3.
struct Tolerance {
  double peak = 0, post_peak = 0;
  std::string source;  // how it was obtained, for the report
};

// From sweeps at the study's size: half the sd over every ok case with `n_grains` grains,
// per D3 (none for a D3 with fewer than 3 such cases). The cases may come from several
// sweeps (the n_grains sweep's seeds, and other knobs run at that size with settings that
// change no physics, e.g. the integrator knob): a single run's result carries the
// realisation scatter as well as the packing's, and 3 seeds alone can understate both.
// `from` names the sweeps in the tolerance's source text.
std::map<double, Tolerance> tolerance_from_size_sweep(const std::vector<SweepCase>& cases, int n_grains,
                                                      const std::string& from = "n_grains sweep");

// Without that sweep: the seed sd at the sweep's own size, pooled over every value whose
// seeds all finished (more degrees of freedom than the reference's few seeds), scaled by
// sqrt(n / n_study) (a sample mean's scatter falls as 1/sqrt(N) for N grains), halved.
// nullopt if fewer than two values have two seeds.
std::optional<Tolerance> tolerance_from_pooled_scatter(const std::vector<SweepPoint>& points, double d3, int n,
                                                       int n_study);

struct Knee {
  std::optional<std::string> value_text;  // nullopt: no value qualifies
  double cost = 0;                        // summed over D3
  std::vector<std::string> rejected;      // "VALUE: why" for every value that does not qualify
};

// How an error compares with its tolerance: within (|mean| < tol), beyond (the 95 %
// t-interval of the mean lies wholly outside ±tol: a real effect), not resolved (neither:
// the seeds cannot tell the knob's effect from the realisation scatter).
enum class ErrorVerdict { within, beyond, not_resolved };
ErrorVerdict error_verdict(const study::SampleStats& error, double tolerance);
const char* verdict_name(ErrorVerdict v);

// The cheapest value (cost summed over D3) at which, for every D3, every seed finished ok
// and the peak and post-peak q/p errors are within the D3's tolerance. The reference
// value always qualifies. Each rejected value says whether it is beyond or not resolved.
Knee find_knee(const std::vector<SweepPoint>& points, const std::map<double, Tolerance>& tolerance);

// What becomes of the default: it moves to the knee when the knee is cheaper by at least
// kMinSpeedup, or when the default itself is shown wrong (a failed seed, or an error
// beyond the tolerance); else it stays, its errors within the tolerance or not resolved
// (the seeds cannot tell it from the reference: staying is then the choice that needs no
// claim). Below kMinSpeedup a knee is not "cheaper": the machine's speed drifts by ±15 %
// between cases, so a smaller gain cannot be told from the drift.
constexpr double kMinSpeedup = 1.2;
struct DefaultDecision {
  bool moves = false;
  std::string reason;
};
DefaultDecision decide_default(const std::vector<SweepPoint>& points, const std::map<double, Tolerance>& tolerance,
                               const Knee& knee, double default_value);

}  // namespace fdem::sweep
