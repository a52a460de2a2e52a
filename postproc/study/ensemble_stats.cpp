#include "postproc/study/ensemble_stats.h"

#include <cmath>
#include <limits>

namespace fdem::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of the incomplete beta function (modified Lentz's method).
double beta_continued_fraction(double a, double b, double x) {
  constexpr int kMaxIter = 500;
  constexpr double kEps = 1e-16, kTiny = 1e-300;
  const double qab = a + b, qap = a + 1, qam = a - 1;
  double c = 1, d = 1 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1 / d;
  double h = d;
  // One Lentz update of (c, d) for the partial numerator aa; returns the factor it
  // multiplies h by. Each m takes two: the even and the odd term of the fraction.
  const auto lentz_step = [&](double aa) {
    d = 1 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    return d * c;
  };
  for (int m = 1; m <= kMaxIter; ++m) {
    const int m2 = 2 * m;
    h *= lentz_step(m * (b - m) * x / ((qam + m2) * (a + m2)));
    const double del = lentz_step(-(a + m) * (qab + m) * x / ((a + m2) * (qap + m2)));
    h *= del;
    if (std::fabs(del - 1) < kEps) break;
  }
  return h;
}

// Regularised incomplete beta function I_x(a, b).
double incomplete_beta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1) / (a + b + 2)) return front * beta_continued_fraction(a, b, x) / a;
  return 1 - front * beta_continued_fraction(b, a, 1 - x) / b;
}

// P(T > t) for t ≥ 0.
double upper_tail(double t, double dof) {
  return 0.5 * incomplete_beta(0.5 * dof, 0.5, dof / (dof + t * t));
}

std::vector<double> finite(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v)
    if (std::isfinite(x)) out.push_back(x);
  return out;
}

}  // namespace

double student_t_cdf(double t, double dof) {
  if (!(dof > 0) || std::isnan(t)) return kNaN;
  const double tail = upper_tail(std::fabs(t), dof);
  return t >= 0 ? 1 - tail : tail;
}

double student_t_quantile(double p, double dof) {
  if (!(p > 0 && p < 1) || !(dof > 0)) return kNaN;
  if (p == 0.5) return 0;
  if (p < 0.5) return -student_t_quantile(1 - p, dof);
  // Solve upper_tail(t) = 1 − p (decreasing in t) by bisection on a bracket [lo, hi].
  const double q = 1 - p;
  double lo = 0, hi = 1;
  while (upper_tail(hi, dof) > q) {
    lo = hi;
    hi *= 2;
    if (hi > 1e300) return std::numeric_limits<double>::infinity();
  }
  for (int i = 0; i < 300 && hi - lo > 1e-13 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (upper_tail(mid, dof) > q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SampleStats sample_stats(const std::vector<double>& values, double level) {
  const std::vector<double> v = finite(values);
  SampleStats s;
  s.n = static_cast<int>(v.size());
  s.mean = s.sd = s.se = s.half_width = s.low = s.high = kNaN;
  if (s.n == 0) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(ss / (s.n - 1));
  s.se = s.sd / std::sqrt(double(s.n));
  s.half_width = student_t_quantile(0.5 * (1 + level), s.n - 1) * s.se;
  s.low = s.mean - s.half_width;
  s.high = s.mean + s.half_width;
  return s;
}

SlopeFit fit_slope(const std::vector<double>& x, const std::vector<double>& y, double level) {
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      xs.push_back(x[i]);
      ys.push_back(y[i]);
    }
  SlopeFit f;
  f.n = static_cast<int>(xs.size());
  f.dof = f.n - 2;
  f.slope = f.intercept = f.se_slope = f.low = f.high = kNaN;
  if (f.n < 2) return f;
  double mx = 0, my = 0;
  for (int i = 0; i < f.n; ++i) {
    mx += xs[i];
    my += ys[i];
  }
  mx /= f.n;
  my /= f.n;
  double sxx = 0, sxy = 0;
  for (int i = 0; i < f.n; ++i) {
    sxx += (xs[i] - mx) * (xs[i] - mx);
    sxy += (xs[i] - mx) * (ys[i] - my);
  }
  if (!(sxx > 0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  if (f.n < 3) return f;
  double rss = 0;
  for (int i = 0; i < f.n; ++i) {
    const double r = ys[i] - f.intercept - f.slope * xs[i];
    rss += r * r;
  }
  f.se_slope = std::sqrt(rss / f.dof / sxx);
  const double hw = student_t_quantile(0.5 * (1 + level), f.dof) * f.se_slope;
  f.low = f.slope - hw;
  f.high = f.slope + hw;
  return f;
}

DifferenceInterval welch_difference(const std::vector<double>& a, const std::vector<double>& b,
                                    double level) {
  const SampleStats sa = sample_stats(a, level), sb = sample_stats(b, level);
  DifferenceInterval d;
  d.n_a = sa.n;
  d.n_b = sb.n;
  d.difference = sa.mean - sb.mean;
  d.dof = d.low = d.high = kNaN;
  if (sa.n < 2 || sb.n < 2) return d;
  const double va = sa.se * sa.se, vb = sb.se * sb.se;  // squared standard errors
  const double se = std::sqrt(va + vb);
  if (!(se > 0)) {  // both samples constant: the difference is exact
    d.dof = sa.n + sb.n - 2;
    d.low = d.high = d.difference;
    return d;
  }
  d.dof = (va + vb) * (va + vb) /
          (va * va / (sa.n - 1) + vb * vb / (sb.n - 1));
  const double hw = student_t_quantile(0.5 * (1 + level), d.dof) * se;
  d.low = d.difference - hw;
  d.high = d.difference + hw;
  return d;
}

Verdict sign_verdict(double low, double high, int direction) {
  if (!std::isfinite(low) || !std::isfinite(high)) return Verdict::not_tested;
  const double lo = direction > 0 ? low : -high, hi = direction > 0 ? high : -low;
  if (lo > 0) return Verdict::holds;
  if (hi < 0) return Verdict::does_not_hold;
  return Verdict::not_resolved;
}

Verdict bound_verdict(double low, double high, double bound) {
  if (!std::isfinite(low) || !std::isfinite(high)) return Verdict::not_tested;
  if (high <= bound) return Verdict::holds;
  if (low > bound) return Verdict::does_not_hold;
  return Verdict::not_resolved;
}

Verdict band_verdict(double low, double high, double lo, double hi) {
  if (!std::isfinite(low) || !std::isfinite(high)) return Verdict::not_tested;
  if (low >= lo && high <= hi) return Verdict::holds;
  if (high < lo || low > hi) return Verdict::does_not_hold;
  return Verdict::not_resolved;
}

}  // namespace fdem::study
