#pragma once
// The statistical core of the claim checklist: does a quantity change with D3 in the
// claimed direction by more than the sample-to-sample scatter? A claim "holds" only when
// the difference it rests on exceeds the spread measured with the second seed.
#include <string>
#include <vector>

namespace fdem::study {

enum class Verdict { holds, does_not_hold, not_tested };
const char* verdict_name(Verdict v);  // "holds", "does not hold", "not tested"

// Several sub-checks of one claim: any failure fails it; else any untested leaves it
// untested; else it holds.
Verdict combine(const std::vector<Verdict>& parts);

struct TrendPoint {
  double d3 = 0, value = 0;
};

struct TrendCheck {
  Verdict verdict = Verdict::not_tested;
  double change = 0;      // direction · (value at largest D3 − value at smallest D3)
  double worst_step = 0;  // smallest direction · (consecutive difference), < 0 = reversal
  double spread = 0;      // the scatter used (0 when it could not be measured)
  std::string detail;     // the numbers, for the report
};

// direction = +1 (increases with D3) or −1 (decreases). Points with a NaN value are
// ignored; fewer than two left = not tested. Holds iff change > spread and no
// consecutive step goes the wrong way by more than spread.
TrendCheck check_trend(std::vector<TrendPoint> points, int direction, double spread);

// a − b > spread (NaN anywhere except spread = not tested; NaN spread counts as 0).
Verdict check_exceeds(double a, double b, double spread);

// Short number formatting shared by the report (3 significant digits, "n/a" for NaN).
std::string fmt_num(double v);

}  // namespace fdem::study
