#pragma once
// The rows of one knob's sweep, results/speed_accuracy/KNOB.csv (bench/speed_accuracy.sh):
// one finished case each (knob value, D3, seed), with its results and status.
#include <map>
#include <string>
#include <vector>

namespace fdem::sweep {

// The results every row carries, in the CSV's order.
const std::vector<std::string>& sweep_metrics();  // peak_qp, post_peak_qp, ..., peak_ac

struct SweepCase {
  std::string knob;
  std::string value_text;  // as the sweep wrote it ("6.7e-4"): the label of charts and tables
  double value = 0;
  double d3 = 0;
  int seed = 0;
  int n_grains = 0;
  long long steps = 0;
  double wall_s = 0;                     // the shear stage's wall seconds on an idle machine
  std::map<std::string, double> metric;  // sweep_metrics() → value (NaN: not computed)
  std::string status;                    // "ok" or what failed
  int line = 0;                          // in the CSV, for messages
  bool ok() const { return status == "ok"; }
};

// Reads KNOB.csv by column name. Throws std::runtime_error "file:line: ..." for a missing
// column, a value, D3, seed, n_grains or steps that is not a number, or a row of another
// knob than the first row's.
std::vector<SweepCase> read_sweep_csv(const std::string& path);

// Two knob values are the same value when their numbers are (the CSV may write 1e-3 or
// 0.001).
bool same_value(double a, double b);

}  // namespace fdem::sweep
