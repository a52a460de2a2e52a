#pragma once
// The statistical core of the claim checklist: does a quantity change with D3 in the
// claimed direction? The slope over every seed (check_slope) must exclude 0 at 95 %
// confidence.
#include <string>
#include <vector>

namespace fdem::study {

// not_resolved: an ensemble's confidence interval reaches both sides (or a half of the
// seeds does not replicate the verdict, verdict_rule.h): neither holds nor does not hold
// at this ensemble size.
enum class Verdict { holds, does_not_hold, not_tested, not_resolved };
// "holds", "does not hold", "not tested", "not resolved at this ensemble size"
const char* verdict_name(Verdict v);

// Several sub-checks of one claim: any failure fails it; else any unresolved leaves it
// not resolved; else any untested leaves it untested; else it holds.
Verdict combine(const std::vector<Verdict>& parts);

struct TrendPoint {
  double d3 = 0, value = 0;
};

// The ensemble's trend test: least-squares slope of the per-case values against D3
// (every seed of every D3 a point), with its two-sided 95 % Student t-interval on n − 2
// degrees of freedom. Holds if the interval excludes 0 with the claimed sign
// (direction), does not hold if it excludes 0 with the other sign, not resolved
// otherwise; not tested with fewer than 3 points or a single D3.
struct SlopeCheck {
  Verdict verdict = Verdict::not_tested;
  int n = 0, dof = 0;
  double slope = 0, low = 0, high = 0;  // per unit D3
  std::string detail;                   // slope, interval and the mean per D3
  std::string brief;                    // "slope 1.02 [0.95, 1.09]"
};
SlopeCheck check_slope(const std::vector<TrendPoint>& points, int direction);

// Short number formatting shared by the report (3 significant digits, "n/a" for NaN).
std::string fmt_num(double v);

}  // namespace fdem::study
