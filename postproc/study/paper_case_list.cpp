#include "postproc/study/paper_case_list.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace fdem::study {
namespace {

double d3_value(const std::string& text, const char* option) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v) || v < 0)
    throw std::invalid_argument(fmt::format("{} must be a number >= 0, not '{}'", option, text));
  return v;
}

CaseTemplate series_case(const std::string& d3, const char* option) {
  d3_value(d3, option);
  CaseTemplate t;
  t.name = d3_case_name(d3);
  t.d3 = d3;
  return t;
}

}  // namespace

std::string d3_case_name(const std::string& d3) { return fmt::format("d3_{:.2f}", d3_value(d3, "D3")); }

StudySpec paper_study_spec(const PaperListOptions& opt) {
  StudySpec spec;
  spec.study = "paper";
  spec.seed = opt.seed;
  spec.seeds = opt.seeds;
  for (const std::string& d3 : opt.d3) {
    spec.cases.push_back(series_case(d3, "--d3"));
    spec.cases.back().seed = opt.seed;
  }
  if (opt.scatter_d3 && !opt.seeds) {
    CaseTemplate t = series_case(*opt.scatter_d3, "--scatter-d3");
    t.reference = t.name;
    t.name += fmt::format("_seed{}", opt.seed + 1);
    t.role = "scatter";
    t.seed = opt.seed + 1;
    spec.cases.push_back(t);
  }
  if (opt.rate_d3) {
    CaseTemplate t = series_case(*opt.rate_d3, "--rate-d3");
    t.reference = t.name;
    t.name += fmt::format("_slow{:g}", 1 / std::stod(opt.rate_factor));
    t.role = "rate";
    t.rate_factor = opt.rate_factor;
    t.seed = opt.seed;
    spec.cases.push_back(t);
  }
  return spec;
}

}  // namespace fdem::study
