#pragma once
// The two-sample Kolmogorov–Smirnov test: whether two samples could come from one
// distribution. D is the largest distance between their empirical distribution functions;
// its p-value is the asymptotic Kolmogorov distribution at λ = (√n_e + 0.12 + 0.11/√n_e)·D,
// n_e = n m/(n + m) (Stephens' correction, good for n_e ≥ 4):
//   Q(λ) = 2 Σ_{k≥1} (−1)^{k−1} exp(−2 k² λ²).
// (Boost.Math 1.74, Debian's, has no Kolmogorov distribution, and GSL none either.)
#include <vector>

namespace fdem {

struct KsResult {
  double statistic = 0;  // D
  double p_value = 1;
  int n = 0, m = 0;
  // The test at `alpha` rejects "one distribution".
  bool rejects(double alpha = 0.05) const { return p_value < alpha; }
};

// NaN values are left out. Both samples need at least one value (else std::invalid_argument).
KsResult two_sample_ks(std::vector<double> a, std::vector<double> b);

// Q(λ), the probability that the Kolmogorov statistic exceeds λ.
double kolmogorov_q(double lambda);

}  // namespace fdem
