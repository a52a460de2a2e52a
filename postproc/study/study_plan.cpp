#include "postproc/study/study_plan.h"

#include "postproc/study/paper_case_list.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace fdem::study {
namespace {

double number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

// awk's printf "%.6g", as the runner printed its rates (case.json keeps them so).
std::string g6(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string executable(const char* env, const std::string& fallback) {
  const char* v = std::getenv(env);
  return v && *v ? v : fallback;
}

std::vector<CaseLine> case_lines(const RunOptions& o) {
  if (!o.cases_file.empty()) return expand_cases(read_study_spec(o.cases_file));
  PaperListOptions p;
  p.d3.clear();
  std::istringstream words(o.d3_list);
  for (std::string w; words >> w;) p.d3.push_back(w);
  p.seed = std::stoi(o.seed);
  if (!o.seeds.empty()) p.seeds = std::stoi(o.seeds);
  p.scatter_d3 = o.with_scatter ? std::optional<std::string>(o.scatter_d3) : std::nullopt;
  p.rate_d3 = o.with_rate ? std::optional<std::string>(o.rate_d3) : std::nullopt;
  return expand_cases(paper_study_spec(p));
}

}  // namespace

std::string strain_rate_at(const RunOptions& o, const std::string& pressure) {
  return g6(number(o.inertial) / (number(o.diameter) * std::sqrt(number(o.density) / number(pressure))));
}

std::string case_strain_rate(const RunOptions& o, const std::string& study_rate, const CaseLine& c) {
  std::string base = study_rate;
  for (const auto& [name, value] : c.vars)
    if (name == "pressure" && o.strain_rate.empty()) base = strain_rate_at(o, value);
  return g6(number(base) * number(c.rate_factor));
}

std::string setting_of_run(const RunOptions& o, const std::vector<std::pair<std::string, std::string>>& defaults,
                           const std::string& name) {
  for (const auto& v : o.vars)
    if (v.first == name) return v.second;
  for (const auto& d : defaults)
    if (d.first == name) return d.second;
  return "";
}

StudyPlan plan_study(RunOptions o, const std::string& source_dir) {
  StudyPlan p;
  p.source_dir = source_dir;
  try {
    if (!o.cases_file.empty()) {
      if (!o.list_options.empty())
        throw RunOptionError(fmt::format("{}: the case list {} defines the cases, grains, seeds and strain",
                                         o.list_options.front(), o.cases_file));
      const StudySpec spec = read_study_spec(o.cases_file);
      p.study_name = spec.study;
      o.n_grains = std::to_string(spec.grains);
      o.seed = std::to_string(spec.seed);
      o.seeds = spec.seeds ? std::to_string(*spec.seeds) : "";
      o.target = spec.target_strain;
    }
    const std::string defaults_name = "input_scripts/in.fdem_defaults";
    const auto defaults = read_index_settings(source_dir + "/" + defaults_name);
    check_run_options(o, defaults, defaults_name);
    p.rate = o.strain_rate.empty() ? strain_rate_at(o, o.pressure) : o.strain_rate;
    p.dt_safety = setting_of_run(o, defaults, "dt_safety");
    if (p.dt_safety.empty()) throw RunOptionError("no dt_safety in --var or " + defaults_name);
    p.kn = setting_of_run(o, defaults, "kn");
    for (CaseLine& c : case_lines(o)) {
      // A case's settings are settings of the defaults that no --var gives too (the
      // solver would see them twice and refuse them).
      for (const auto& [name, value] : c.vars) {
        if (std::none_of(defaults.begin(), defaults.end(), [&](const auto& d) { return d.first == name; }))
          throw RunOptionError(fmt::format("case {} of {}: setting {}: not a setting of {}", c.name, o.cases_file,
                                           name, defaults_name));
        for (const auto& v : o.vars)
          if (v.first == name)
            throw RunOptionError(fmt::format("--var {}: case {} of {} sets it itself", name, c.name, o.cases_file));
      }
      const std::string rate = case_strain_rate(o, p.rate, c);
      p.cases.push_back({std::move(c), rate});
    }
  } catch (const RunOptionError&) {
    throw;
  } catch (const std::exception& e) {  // a case list or a D3 it cannot read
    throw RunOptionError(e.what());
  }
  p.selected = p.cases;
  if (o.only_case) {
    p.selected.clear();
    for (std::size_t i = 0; i < p.cases.size(); ++i)
      if (o.only_case_is_index ? *o.only_case == std::to_string(i) : *o.only_case == p.cases[i].line.name)
        p.selected.push_back(p.cases[i]);
    if (p.selected.size() != 1)
      throw RunOptionError(fmt::format("no case '{}{}' (see --list)", o.only_case_is_index ? "#" : "", *o.only_case));
  }
  const std::string build = o.build.empty() ? source_dir + "/build" : o.build;
  p.docs = o.docs.empty() ? source_dir + "/docs" : o.docs;
  p.results = o.results.empty() ? source_dir + "/results/study_2000" : o.results;
  p.liggghts = executable("FDEM_LIGGGHTS", build + "/liggghts_plugin/liggghts_fdem");
  p.fourier_gen = executable("FDEM_FOURIER_GEN", build + "/fourier_gen/fourier_gen");
  p.report_exe = executable("FDEM_STUDY_REPORT", build + "/postproc/study/fdem_study_report");
  p.group_report_exe = executable("FDEM_GROUP_REPORT", build + "/postproc/study/fdem_group_report");
  p.mpirun = executable("FDEM_MPIRUN", "mpirun");
  p.options = std::move(o);
  return p;
}

std::string plan_header(const StudyPlan& p) {
  const RunOptions& o = p.options;
  std::string seeds;
  if (!o.seeds.empty())
    seeds = fmt::format(" (seeds {}..{} per {})", o.seed, std::stoi(o.seed) + std::stoi(o.seeds) - 1,
                        o.cases_file.empty() ? "D3" : "case");
  return fmt::format("study {}: {} cases{}, n={}, eps_a={}, rate {} 1/s (I={} at d={} m, p={} Pa), {} ranks x {} jobs",
                     o.study, p.selected.size(), seeds, o.n_grains, o.target, p.rate, o.inertial, o.diameter,
                     o.pressure, o.ranks, o.jobs);
}

}  // namespace fdem::study
