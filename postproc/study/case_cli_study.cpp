// fdem_case run-study, run-case: the batch runner itself (input_scripts/run_study.sh is
// `exec fdem_case run-study SOURCE_DIR "$@"`): its options read and checked
// (run_options.h, study_plan.h), the committed cases restored, the cases run by worker
// processes (run-case, case_attempt.h) and the report written (study_runner.h). A
// refused command line is said on stderr as the runner's ("run_study.sh: ..."), exit 2.
#include "postproc/study/case_attempt.h"
#include "postproc/study/case_commands.h"
#include "postproc/study/child_process.h"
#include "postproc/study/study_runner.h"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include <unistd.h>

namespace fdem::study::cli {
namespace {

// The fdem_case the runner starts its workers and monitors with: FDEM_CASE (the tests'
// stand-in), else this one.
std::string case_tool() {
  const char* v = std::getenv("FDEM_CASE");
  return v && *v ? v : std::filesystem::read_symlink("/proc/self/exe").string();
}

void require_executable(const std::string& exe) {
  if (access(exe.c_str(), X_OK) != 0)
    throw RunOptionError(exe + " not found or not executable (build first: bash scripts/build.sh, or --build DIR)");
}

// `body(plan)` for the runner's options `args`: --help and --list answered here, the
// executables a run needs checked; a refusal said as the runner's, exit 2.
int with_plan(const std::vector<std::string>& args, const std::string& source,
              const std::function<int(const StudyPlan&)>& body) {
  try {
    RunOptions options = parse_run_options(args);
    if (options.help) {
      fmt::print("{}", run_usage());
      return 0;
    }
    const StudyPlan p = plan_study(std::move(options), source);
    const RunOptions& o = p.options;
    if (o.list) {
      for (std::size_t i = 0; i < p.cases.size(); ++i) fmt::print("{} {}\n", i, p.cases[i].line.name);
      return 0;
    }
    require_executable(p.fourier_gen);
    if (!o.report_only && !o.restore_only) {
      const std::string input = p.source_dir + "/input_scripts/in.biaxial";
      if (access(input.c_str(), R_OK) != 0) throw RunOptionError(input + " not found");
      require_executable(p.liggghts);
    }
    std::fflush(stdout);
    return body(p);
  } catch (const RunOptionError& e) {
    if (e.with_usage) fmt::print(stderr, "{}", run_usage());
    fmt::print(stderr, "run_study.sh: {}\n", e.what());
    return 2;
  }
}

}  // namespace

void add_study_commands(CLI::App& app, int& status) {
  struct Opts {
    std::string source, name;
    long reference_job = 0;
  };
  auto o = std::make_shared<Opts>();

  auto* study = app.add_subcommand("run-study", "the batch runner (input_scripts/run_study.sh): run-study SOURCE_DIR "
                                                "OPTIONS...; its options: run-study SOURCE_DIR --help");
  study->set_help_flag();  // --help is the runner's option
  study->prefix_command();
  study->add_option("source_dir", o->source, "the source tree (its input_scripts/)")->required();
  study->callback([study, o, &status] {
    const auto args = study->remaining();
    status = with_plan(args, o->source, [&](const StudyPlan& p) { return run_study(p, case_tool(), args); });
  });

  auto* one = app.add_subcommand("run-case", "one case of the batch runner to its end, with its retry (run-study's "
                                             "worker): run-case SOURCE_DIR --name NAME [--reference-job PID] "
                                             "OPTIONS...");
  one->prefix_command();
  one->add_option("source_dir", o->source, "the source tree (its input_scripts/)")->required();
  one->add_option("--name", o->name, "the case (a name of --list)")->required();
  one->add_option("--reference-job", o->reference_job, "the process running a rate case's reference, whose "
                                                        "consolidated state it waits for");
  one->callback([one, o, &status] {
    status = with_plan(one->remaining(), o->source, [&](const StudyPlan& p) {
      for (const PlannedCase& c : p.cases)
        if (c.line.name == o->name) {
          forward_stop_signals();
          return run_planned_case(p, c, case_tool(), static_cast<pid_t>(o->reference_job));
        }
      throw RunOptionError(fmt::format("no case '{}' (see --list)", o->name));
    });
  });
}

}  // namespace fdem::study::cli
