#pragma once
// A knob's sweep as docs/speed_accuracy.md shows it (a Markdown table and the knee), and
// as its chart plots it (one gnuplot data file per D3).
#include "postproc/sweep/sweep_summary.h"

#include <map>
#include <string>
#include <vector>

namespace fdem::sweep {

struct SweepLabels {
  std::string knob;
  std::string reference_text, default_text;
  bool paired = true;  // as given to summarize_sweep
  CostMeasure cost = CostMeasure::wall_seconds;  // likewise
};

// The table: per D3 and value, seeds ok, seed mean ± sd of peak and post-peak q/p, their
// error against the reference (mean and 95 % t-interval), max contraction, final eps_v,
// M_b plateau, peak a_c (seed means), the cost and what failed; then the margin, the knee
// against the default (with the speed-up it buys) and why the other values do not qualify.
// A margin of 0 (no knee sought) is not printed.
// `knee` nullptr: no knee is sought (a knob that is not a default, e.g. n_grains).
std::string sweep_markdown(const SweepLabels& labels, const std::vector<SweepPoint>& points,
                           const Margin& margin, const Knee* knee);

// DIR/d3_X.dat, one line per value whose seeds finished ok: cost, peak error, peak sd,
// post-peak error, post-peak sd, value label, sorted by cost; DIR/failed.txt: one line
// "VALUE: STATUS (d3 X)" per failure. Files are written atomically.
void write_chart_data(const std::vector<SweepPoint>& points, const std::string& dir);

}  // namespace fdem::sweep
