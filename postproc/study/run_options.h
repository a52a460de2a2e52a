#pragma once
// The options of the batch runner (input_scripts/run_study.sh, docs/study_howto.md), read
// and checked before anything runs. Every value is kept as its text: case.json and the
// solver get the numbers as they were given.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fdem::study {

// A refused command line; what() is the runner's message ("option --jobs needs a value").
// with_usage: the usage text goes before it (an unknown option).
struct RunOptionError : std::runtime_error {
  explicit RunOptionError(const std::string& what, bool usage = false) : std::runtime_error(what), with_usage(usage) {}
  bool with_usage;
};

struct RunOptions {
  std::string study = "out/study", build, docs, results;  // build/docs/results: "" = under the source tree
  std::string cases_file;
  std::string d3_list = "0 0.02 0.06 0.12 0.18", n_grains = "2000", seed = "1", seeds, target = "0.30";
  // The default rate from the inertial number I = rate * d * sqrt(rho / p). Quasi-static
  // needs I <= 1e-3 (1.49 /s); I = 6.7e-4 gives 1.0 /s, at which the sigma_xx servo holds
  // 1 MPa within 0.25 % (docs/servo_tuning.md) and the measured I stays below 6e-4.
  std::string inertial = "6.7e-4", diameter = "0.013", density = "2650", pressure = "1e6";
  std::string strain_rate;  // given: overrides the inertial number's rate
  std::string ranks = "2", retry_ranks = "1", jobs = "1", poll = "10", dump_every = "20000";
  std::string scatter_d3 = "0.12", rate_d3 = "0.12";
  bool with_scatter = true, with_rate = true;
  std::optional<std::string> only_case;  // --case NAME, or --case-index K (the last given)
  bool only_case_is_index = false;
  bool list = false, report = true, report_only = false, restore_only = false, help = false;
  std::vector<std::pair<std::string, std::string>> vars;  // --var NAME VALUE, in order
  std::vector<std::string> list_options;  // options a case list defines itself, as given
};

// The command line (without the program name). Refuses an option without its value, and
// an unknown option; stops at --help (help = true).
RunOptions parse_run_options(const std::vector<std::string>& args);

// The usage text (--help), with the defaults of `RunOptions{}`.
std::string run_usage();

// The index settings of an input script of settings (input_scripts/in.fdem_defaults):
// `variable NAME index VALUE` lines, in order.
std::vector<std::pair<std::string, std::string>> read_index_settings(const std::string& path);

// Checks the values: whole numbers and positive numbers named with the option and the
// value, --seeds, and every --var a setting of `settings` given once that the runner does
// not set itself. `defaults_name` names the settings file in the messages.
void check_run_options(const RunOptions& o, const std::vector<std::pair<std::string, std::string>>& settings,
                       const std::string& defaults_name);

}  // namespace fdem::study
