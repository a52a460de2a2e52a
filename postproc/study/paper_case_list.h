#pragma once
// The paper's study as the runner lists it without a case list (input_scripts/
// run_study.sh --d3 ... --seeds N, docs/study_howto.md "What it runs"), as a StudySpec
// that expand_cases() turns into the case lines:
//  - one seed (no --seeds): d3_<D3> for every D3 (seed S), d3_<X>_seed<S+1> (the second
//    seed at the scatter D3, role scatter) and d3_<R>_slow4 (the sample of d3_<R> sheared
//    at the rate factor, role rate);
//  - an ensemble (--seeds N): d3_<D3>_s<k> for the seeds k = S..S+N-1, seed-major, then
//    d3_<R>_slow4_s<k>; no scatter case (the seeds are the scatter).
// A D3 of the name is printed with two decimals ("d3_0.12"), the case line keeps the D3
// as written.
#include "postproc/study/study_spec.h"

#include <optional>
#include <string>
#include <vector>

namespace fdem::study {

struct PaperListOptions {
  std::vector<std::string> d3 = {"0", "0.02", "0.06", "0.12", "0.18"};
  int seed = 1;
  std::optional<int> seeds;  // an ensemble of that many seeds
  std::optional<std::string> scatter_d3 = std::string("0.12");  // none: --no-scatter
  std::optional<std::string> rate_d3 = std::string("0.12");     // none: --no-rate
  std::string rate_factor = "0.25";
};

// Throws std::invalid_argument naming the option and the value for a D3 that is not a
// number (--d3, --scatter-d3, --rate-d3).
StudySpec paper_study_spec(const PaperListOptions& opt);

// "d3_0.12": the name of the D3 series case of `d3` (a number's text).
std::string d3_case_name(const std::string& d3);

}  // namespace fdem::study
