#include "postproc/study/run_options.h"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

namespace fdem::study {
namespace {

const std::set<std::string> kSwitches = {"--no-scatter", "--no-rate", "--list", "--no-report",
                                         "--report-only", "--restore-only", "-h", "--help"};
// Options a case list defines itself: refused with --cases.
const std::set<std::string> kListOptions = {"--d3", "--n", "--seed", "--seeds", "--target-strain",
                                            "--scatter-d3", "--no-scatter", "--rate-d3", "--no-rate"};

bool is_option(const std::string& a) { return a.rfind("--", 0) == 0; }

// An integer >= min, as bash's [[ =~ ^[0-9]+$ ]] && (( 10#V >= min )) read it.
bool whole_at_least(const std::string& v, int min) {
  static const std::regex digits("[0-9]+");
  if (!std::regex_match(v, digits)) return false;
  const auto first = v.find_first_not_of('0');
  if (first == std::string::npos) return min <= 0;
  return v.size() - first > 9 || std::stoi(v.substr(first)) >= min;
}

bool positive_number(const std::string& v) {
  static const std::regex number("[+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?");
  return std::regex_match(v, number) && std::strtod(v.c_str(), nullptr) > 0;
}

}  // namespace

RunOptions parse_run_options(const std::vector<std::string>& args) {
  RunOptions o;
  std::map<std::string, std::string*> value_of = {
      {"--cases", &o.cases_file}, {"--study", &o.study}, {"--build", &o.build}, {"--docs", &o.docs},
      {"--results", &o.results}, {"--d3", &o.d3_list}, {"--n", &o.n_grains}, {"--seed", &o.seed},
      {"--seeds", &o.seeds}, {"--target-strain", &o.target}, {"--inertial", &o.inertial},
      {"--diameter", &o.diameter}, {"--density", &o.density}, {"--pressure", &o.pressure},
      {"--strain-rate", &o.strain_rate}, {"--ranks", &o.ranks}, {"--retry-ranks", &o.retry_ranks},
      {"--jobs", &o.jobs}, {"--scatter-d3", &o.scatter_d3}, {"--rate-d3", &o.rate_d3}, {"--poll", &o.poll},
      {"--dump-every", &o.dump_every}};
  for (std::size_t k = 0; k < args.size();) {
    const std::string& a = args[k];
    // Every option but the switches takes a value (--var two): a missing one is refused,
    // not read from past the end of the line.
    const auto has_value = [&](std::size_t i) { return k + i < args.size() && !is_option(args[k + i]); };
    if (a == "--var" && !(has_value(1) && has_value(2)))
      throw RunOptionError("--var needs a NAME and a VALUE (--var NAME VALUE)");
    if (is_option(a) && !kSwitches.count(a) && a != "--var" && !has_value(1))
      throw RunOptionError(fmt::format("option {} needs a value", a));
    if (kListOptions.count(a)) o.list_options.push_back(a);
    if (a == "-h" || a == "--help") {
      o.help = true;
      return o;
    } else if (a == "--var") {
      o.vars.emplace_back(args[k + 1], args[k + 2]);
      k += 3;
    } else if (a == "--case" || a == "--case-index") {
      o.only_case = args[k + 1];
      o.only_case_is_index = a == "--case-index";
      o.report = false;
      k += 2;
    } else if (value_of.count(a)) {
      *value_of[a] = args[k + 1];
      k += 2;
    } else if (kSwitches.count(a)) {
      if (a == "--no-scatter") o.with_scatter = false;
      if (a == "--no-rate") o.with_rate = false;
      if (a == "--list") o.list = true;
      if (a == "--no-report") o.report = false;
      if (a == "--report-only") o.report_only = true;
      if (a == "--restore-only") o.restore_only = true;
      k += 1;
    } else {
      throw RunOptionError(fmt::format("unknown option '{}'", a), true);
    }
  }
  return o;
}

std::string run_usage() {
  const RunOptions d;
  return fmt::format(R"(Usage: input_scripts/run_study.sh [options]
  --study DIR          study folder (default {study})
  --build DIR          build tree with the executables (default: the source tree's build/)
  --docs DIR           where study.md and figures/ go (default: the source tree's docs/)
  --results DIR        where the finished cases (DIR/NAME/) and study_summary.csv go (default results/study_2000)
  --cases FILE         run the case list FILE (input_scripts/studies/*.json): grains, seeds,
                       strain and every case's D3, pack options and settings come from it
  --d3 "LIST"          D3 values of the main series (default "{d3}")
  --n N                grains per packing (default {n})
  --seed S             seed of the main series (default {seed})
  --seeds N            ensemble: seeds S..S+N-1 at every D3 and for the rate case, cases
                       d3_<D3>_s<k>, d3_<R>_slow4_s<k> (no --scatter-d3 case)
  --target-strain E    axial strain to reach (default {target})
  --inertial I         inertial number the default rate is chosen for (default {inertial})
  --diameter D --density RHO --pressure P   inputs of that choice (default {diameter} {density} {pressure})
  --strain-rate R      explicit strain rate (1/s), overrides --inertial
  --ranks N            MPI ranks per case (default {ranks})
  --retry-ranks N      retry a failed case once from its newest restart on N ranks (default {retry}; 0: off)
  --jobs N             cases run at the same time (default {jobs})
  --scatter-d3 X | --no-scatter     second-seed case (default D3 = {scatter})
  --rate-d3 X | --no-rate           4x slower case (default D3 = {rate})
  --case NAME          run only this case (cluster array jobs), no report
  --case-index K       run only case number K of --list (e.g. $SLURM_ARRAY_TASK_ID)
  --list               print the case names and exit
  --var NAME VALUE     extra in.biaxial variable (repeatable), e.g. --var output_every 500
  --dump-every N       micromechanics dumps every N steps, 0 = none (default {dump})
  --poll S             progress interval in seconds (default {poll})
  --no-report | --report-only   (a case list's report: DOCS/<study>.md, figures in DOCS/figures/<study>/)
  --restore-only       restore the committed cases (RESULTS) into the study folder, run nothing
)",
                     fmt::arg("study", d.study), fmt::arg("d3", d.d3_list), fmt::arg("n", d.n_grains),
                     fmt::arg("seed", d.seed), fmt::arg("target", d.target), fmt::arg("inertial", d.inertial),
                     fmt::arg("diameter", d.diameter), fmt::arg("density", d.density),
                     fmt::arg("pressure", d.pressure), fmt::arg("ranks", d.ranks), fmt::arg("retry", d.retry_ranks),
                     fmt::arg("jobs", d.jobs), fmt::arg("scatter", d.scatter_d3), fmt::arg("rate", d.rate_d3),
                     fmt::arg("dump", d.dump_every), fmt::arg("poll", d.poll));
}

std::vector<std::pair<std::string, std::string>> read_index_settings(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", path));
  std::vector<std::pair<std::string, std::string>> out;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string variable, name, style, value;
    if (words >> variable >> name >> style >> value && variable == "variable" && style == "index")
      out.emplace_back(name, value);
  }
  return out;
}

void check_run_options(const RunOptions& o, const std::vector<std::pair<std::string, std::string>>& settings,
                       const std::string& defaults_name) {
  static const std::regex digits("[0-9]+");
  if (!std::regex_match(o.seed, digits))
    throw RunOptionError(fmt::format("--seed must be a non-negative integer, not '{}'", o.seed));
  // Each numeric option refused naming option and value (--jobs 0 ran nothing; --poll 0
  // killed the progress monitor while the study went on).
  for (const auto& [name, value, min] : {std::tuple<const char*, const std::string&, int>{"--n", o.n_grains, 1},
                                         {"--ranks", o.ranks, 1}, {"--retry-ranks", o.retry_ranks, 0},
                                         {"--jobs", o.jobs, 1}, {"--dump-every", o.dump_every, 0}})
    if (!whole_at_least(value, min))
      throw RunOptionError(fmt::format("{} must be an integer >= {}, not '{}'", name, min, value));
  if (o.only_case && o.only_case_is_index && !whole_at_least(*o.only_case, 0))
    throw RunOptionError(fmt::format("--case-index must be an integer >= 0, not '{}'", *o.only_case));
  for (const auto& [name, value] : {std::pair<const char*, const std::string&>{"--poll", o.poll},
                                    {"--target-strain", o.target}, {"--inertial", o.inertial},
                                    {"--diameter", o.diameter}, {"--density", o.density},
                                    {"--pressure", o.pressure}, {"--strain-rate", o.strain_rate}})
    if (!(value.empty() && std::string(name) == "--strain-rate") && !positive_number(value))
      throw RunOptionError(fmt::format("{} must be a positive number, not '{}'", name, value));
  // --var: a setting of the defaults, given once, and not one the runner sets itself (the
  // solver would see it twice and refuse it; fdem/check_settings).
  const std::map<std::string, std::string> own = {{"target_strain", "give --target-strain"},
                                                  {"strain_rate", "give --strain-rate (or --inertial)"},
                                                  {"dump_every", "give --dump-every"}};
  std::map<std::string, std::string> given;
  for (const auto& [name, value] : o.vars) {
    if (own.count(name)) throw RunOptionError(fmt::format("--var {} {}: {}", name, value, own.at(name)));
    if (name == "scripts" || name == "packing" || name == "out" || name == "resume")
      throw RunOptionError(fmt::format("--var {} {}: set by run_study.sh for each case", name, value));
    bool known = false;
    for (const auto& s : settings) known = known || s.first == name;
    if (!known) throw RunOptionError(fmt::format("--var {} {}: not a setting of {}", name, value, defaults_name));
    if (given.count(name))
      throw RunOptionError(fmt::format("--var {} given twice ('{}', '{}')", name, given[name], value));
    given[name] = value;
  }
  if (!o.seeds.empty() && !whole_at_least(o.seeds, 1))
    throw RunOptionError(fmt::format("--seeds must be a positive integer, not '{}'", o.seeds));
}

}  // namespace fdem::study
