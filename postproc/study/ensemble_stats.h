#pragma once
// Statistics of a study run as an ensemble (several seeds per D3): sample mean,
// standard deviation and Student t confidence intervals, the least-squares slope of a
// metric against D3 with its t-interval, Welch's interval of a difference of two means,
// and the verdict of one interval (on the claimed side of 0, of a bound or of a band:
// holds; wholly on the other side: does not hold; otherwise "not resolved"). How the
// verdicts of a claim's intervals make its verdict: verdict_rule.h.
// NaN values are left out everywhere (a metric that could not be computed for a case).
#include "postproc/study/trend_check.h"

#include <vector>

namespace fdem::study {

// Quantile of Student's t distribution: t such that P(T ≤ t) = p for `dof` degrees of
// freedom (dof > 0, not necessarily an integer, for Welch's interval). Computed by
// bisection on the CDF (regularised incomplete beta function); |error| < 1e-10.
// NaN for p outside (0, 1) or dof ≤ 0.
double student_t_quantile(double p, double dof);

// P(T ≤ t) for Student's t with `dof` degrees of freedom.
double student_t_cdf(double t, double dof);

// n, mean, sample standard deviation (n − 1), standard error sd/√n and the two-sided
// `level` (95 %) t-interval mean ± t_{(1+level)/2, n−1} · sd/√n. n = 1: sd, se and the
// interval are NaN ("n = 1, no interval"); n = 0: everything NaN.
struct SampleStats {
  int n = 0;
  double mean = 0, sd = 0, se = 0;
  double half_width = 0, low = 0, high = 0;  // of the t-interval
};
SampleStats sample_stats(const std::vector<double>& values, double level = 0.95);

// Ordinary least squares y = a + b·x over the finite pairs, with the `level` t-interval
// of the slope b ± t_{(1+level)/2, n−2} · se(b), se(b) = sqrt(RSS/(n−2) / Σ(x − x̄)²).
// Fewer than 3 pairs, or all x equal: slope (if 2 distinct x) but no interval (NaN).
struct SlopeFit {
  int n = 0, dof = 0;
  double slope = 0, intercept = 0, se_slope = 0;
  double low = 0, high = 0;
};
SlopeFit fit_slope(const std::vector<double>& x, const std::vector<double>& y,
                   double level = 0.95);

// Difference of means a − b with Welch's t-interval (unequal variances, Welch–
// Satterthwaite degrees of freedom). Needs n ≥ 2 in both samples, else NaN interval.
struct DifferenceInterval {
  int n_a = 0, n_b = 0;
  double difference = 0, dof = 0, low = 0, high = 0;
};
DifferenceInterval welch_difference(const std::vector<double>& a, const std::vector<double>& b,
                                    double level = 0.95);

// Verdict of an interval [low, high] for a claimed sign (direction +1: positive, −1:
// negative): holds if it excludes 0 on the claimed side, does not hold if it excludes 0
// on the other side, not resolved if it contains 0, not tested if it is NaN.
Verdict sign_verdict(double low, double high, int direction);

// Verdict of an interval against an upper bound: holds if high ≤ bound, does not hold
// if low > bound, not resolved otherwise, not tested if NaN.
Verdict bound_verdict(double low, double high, double bound);

// Verdict of an interval against a band [lo, hi]: holds if it lies inside, does not hold
// if it lies wholly above or wholly below, not resolved otherwise, not tested if NaN.
Verdict band_verdict(double low, double high, double lo, double hi);

}  // namespace fdem::study
