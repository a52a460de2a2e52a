#include "postproc/study/study_runner.h"

#include "postproc/study/case_restore.h"
#include "postproc/study/child_process.h"
#include "postproc/study/runner_output.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>

#include <unistd.h>

namespace fdem::study {
namespace fs = std::filesystem;
namespace {

void require_executable(const std::string& exe) {
  if (access(exe.c_str(), X_OK) != 0)
    throw RunOptionError(exe + " not found (build first: bash scripts/build.sh, or --build DIR)");
}

// Waits for any worker of `running`: false if it did not finish its case.
bool reap_one(std::map<pid_t, std::string>& running) {
  int status = 0;
  const pid_t pid = wait_any_child(status);
  if (pid < 0) {  // none left: the ones not reaped are lost
    running.clear();
    return false;
  }
  running.erase(pid);
  return status == 0;
}

}  // namespace

std::vector<PlannedCase> run_order(const std::vector<PlannedCase>& cases) {
  std::vector<PlannedCase> out;
  for (const auto& c : cases)
    if (c.line.role != "rate") out.push_back(c);
  for (const auto& c : cases)
    if (c.line.role == "rate") out.push_back(c);
  return out;
}

int make_report(const StudyPlan& p) {
  const RunOptions& o = p.options;
  // A case list other than the paper's: its own report (fdem_group_report), DOCS/NAME.md.
  if (!o.cases_file.empty() && p.study_name != "paper") {
    require_executable(p.group_report_exe);
    say(fmt::format("[report] {} {}", p.group_report_exe, o.study));
    return run_child({{p.group_report_exe, o.study, "--cases", o.cases_file, "--markdown",
                       p.docs + "/" + p.study_name + ".md", "--figures", p.docs + "/figures/" + p.study_name,
                       "--summary", p.results + "/study_summary.csv", "--kn", p.kn},
                      ""});
  }
  require_executable(p.report_exe);
  fs::create_directories(p.docs + "/figures");
  const std::string fig2 = p.docs + "/figures/fig2_grains.png";
  if (!fs::exists(fig2) && access(p.fourier_gen.c_str(), X_OK) == 0) {
    say("[report] Figure 2 (fourier_gen figure)");
    if (run_child({{p.fourier_gen, "figure", "--out-dir", o.study + "/figure2"}, o.study + "/figure2.log"}) == 0) {
      const std::string tmp = p.docs + "/figures/.fig2_grains.tmp.png";
      fs::copy_file(o.study + "/figure2/figure2.png", tmp, fs::copy_options::overwrite_existing);
      fs::rename(tmp, fig2);
    } else {
      warn(fmt::format("[report] fourier_gen figure failed, see {}/figure2.log", o.study));
    }
  }
  say(fmt::format("[report] {} {}", p.report_exe, o.study));
  return run_child({{p.report_exe, o.study, "--markdown", p.docs + "/study.md", "--figures", p.docs + "/figures",
                     "--summary", p.results + "/study_summary.csv"},
                    ""});
}

int run_study(const StudyPlan& p, const std::string& case_tool, const std::vector<std::string>& args) {
  const RunOptions& o = p.options;
  fs::create_directories(o.study);
  for (const auto& c : p.selected)
    if (!restore_committed_case(p, c)) throw RunOptionError("a committed case could not be restored (see above)");
  if (o.restore_only) return 0;
  if (o.report_only) return make_report(p);
  say(plan_header(p));
  forward_stop_signals();
  const std::size_t jobs = std::stoul(o.jobs);
  std::map<pid_t, std::string> running;
  std::map<std::string, pid_t> job_of;  // the worker of each case started
  int failed = 0;
  for (const PlannedCase& c : run_order(p.selected)) {
    while (running.size() >= jobs) failed += !reap_one(running);
    if (stop_requested()) break;
    ChildCommand worker{{case_tool, "run-case", p.source_dir, "--name", c.line.name}, ""};
    // A rate case whose reference is still running waits for its consolidated state.
    if (c.line.role == "rate" && job_of.count(c.line.reference) && running.count(job_of[c.line.reference]))
      worker.argv.insert(worker.argv.end(), {"--reference-job", std::to_string(job_of[c.line.reference])});
    worker.argv.insert(worker.argv.end(), args.begin(), args.end());
    const pid_t pid = start_child(worker);
    running[pid] = c.line.name;
    job_of[c.line.name] = pid;
  }
  while (!running.empty()) failed += !reap_one(running);
  if (stop_requested()) return 130;
  if (o.report)
    if (const int rc = make_report(p); rc != 0) return rc;
  if (failed > 0) {
    warn(fmt::format("run_study.sh: {} case(s) failed or unfinished; rerun to resume", failed));
    return 1;
  }
  return 0;
}

}  // namespace fdem::study
