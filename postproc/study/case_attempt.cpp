#include "postproc/study/case_attempt.h"

#include "postproc/study/case_csv.h"
#include "postproc/study/case_publish.h"
#include "postproc/study/case_record.h"
#include "postproc/study/case_timing.h"
#include "postproc/study/child_process.h"
#include "postproc/study/resume_point.h"
#include "postproc/study/runner_output.h"
#include "postproc/study/solver_log.h"

#include "core/atomic_file.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <sched.h>
#include <signal.h>
#include <unistd.h>

namespace fdem::study {
namespace fs = std::filesystem;
namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

std::string setting(const CaseLine& c, const std::string& name) {
  for (const auto& [n, v] : c.vars)
    if (n == name) return v;
  return "";
}

int cpus() {
  cpu_set_t set;
  return sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 1;
}

// One attempt of the case on `ranks` ranks (the steps of docs/study_howto.md,
// "Interrupting and resuming"): 0 finished, 1 not, 130 stopped.
class Attempt {
 public:
  Attempt(const StudyPlan& p, const PlannedCase& c, const std::string& case_tool, int ranks)
      : p_(p), o_(p.options), c_(c.line), rate_(c.strain_rate), tool_(case_tool), ranks_(ranks),
        dir_(o_.study + "/" + c_.name), tag_("[" + c_.name + "]") {}

  int run() {
    if (fs::exists(dir_ + "/DONE") && fs::exists(dir_ + "/run/shear.csv") && fs::file_size(dir_ + "/run/shear.csv") > 0) {
      say(tag_ + " finished earlier: skipped");
      return 0;
    }
    // DONE is written after the curve; a DONE without it (the curve lost or never
    // copied) is not a finished case.
    if (fs::exists(dir_ + "/DONE")) {
      warn(fmt::format("{} DONE but no curve ({}/run/shear.csv): not finished, running it", tag_, dir_));
      fs::remove(dir_ + "/DONE");
    }
    fs::create_directories(dir_);
    CaseTiming t = read_timing(dir_);
    attempt_ = ++t.attempts;
    write_timing(dir_, t);
    write_record("running");
    if (!fs::exists(dir_ + "/packing/packing.json") && !pack()) return 1;
    const int solver = run_solver();
    if (solver != 0) return solver;
    return finish();
  }

 private:
  std::string attempt_file(const char* what) const { return fmt::format("{}/{}.attempt{}", dir_, what, attempt_); }

  void write_record(const char* status) {
    CaseRecordText r;
    r.case_dir = dir_;
    r.name = c_.name;
    r.d3 = c_.d3;
    r.seed = std::to_string(c_.seed);
    r.role = c_.role;
    r.reference = c_.reference;
    r.n_grains = o_.n_grains;
    r.ranks = std::to_string(ranks_);
    r.strain_rate = rate_;
    r.rate_factor = c_.rate_factor;
    r.target_strain = o_.target;
    r.inertial_target = o_.inertial;
    r.status = status;
    r.dt_safety = p_.dt_safety;
    r.pack = pack_words(c_);
    r.vars = vars_words(c_);
    write_case_json(dir_, case_record_from_text(r));
  }

  bool pack() {
    say(fmt::format("{} pack: n={} d3={} seed={} {}", tag_, o_.n_grains, c_.d3, c_.seed, pack_words(c_)));
    fs::remove_all(dir_ + "/packing.partial");
    const double t0 = now_s();
    if (pack_case(p_, c_, dir_ + "/packing.partial", dir_ + "/pack.log") != 0) {
      warn(fmt::format("{} fourier_gen pack failed, see {}/pack.log", tag_, dir_));
      return false;
    }
    fs::rename(dir_ + "/packing.partial", dir_ + "/packing");
    CaseTiming t = read_timing(dir_);
    add_pack_time(t, now_s() - t0);
    write_timing(dir_, t);
    return true;
  }

  int run_solver() {
    out_ = dir_ + "/run";
    std::string input = p_.source_dir + "/input_scripts/in.biaxial";
    std::vector<std::string> resume;
    // The newest restart file that is the one its run completed (its seal FILE.sum
    // records its size and SHA-256; docs/fix_fdem_restart.md, "Integrity").
    const std::string restart = resume_point_said(dir_, c_.name);
    const std::string resume_input = p_.source_dir + "/input_scripts/in.biaxial_resume";
    if (!restart.empty()) {
      out_ = fmt::format("{}/resume{}", dir_, attempt_);
      fs::remove_all(out_);
      // The time step and the simulation time come from fix fdem/biaxial's record in
      // the restart file (in.biaxial_resume).
      input = resume_input;
      resume = {"-var", "resume", restart};
      say(fmt::format("{} resuming from {} into {}", tag_, restart, out_));
    } else if (fs::is_directory(out_)) {
      // Interrupted before the first restart file: nothing to resume from, start again.
      const std::string kept = fmt::format("{}/run.interrupted{}", dir_, attempt_);
      fs::rename(out_, kept);
      say(fmt::format("{} no restart file yet: starting again (earlier run kept in {})", tag_, kept));
    }
    // A rate case shears the consolidated state of its reference (the same sample; on 1
    // rank its own consolidation would repeat the reference's bit for bit), when there
    // is one; the reference's consolidation.csv becomes its own when it finishes.
    const std::string ref_dir = o_.study + "/" + c_.reference;
    if (restart.empty() && c_.role == "rate" && fs::exists(ref_dir + "/run/consolidated.restart")) {
      input = resume_input;
      resume = {"-var", "resume", ref_dir + "/run/consolidated.restart"};
      fs::copy_file(ref_dir + "/run/consolidation.csv", dir_ + "/consolidation_of_reference.csv",
                    fs::copy_options::overwrite_existing);
      say(fmt::format("{} shearing the consolidated state of {} ({}/run/consolidated.restart)", tag_, c_.reference,
                      ref_dir));
    }
    fs::create_directories(out_);
    say(fmt::format("{} biaxial: strain rate {} 1/s, target eps_a {}, {} ranks", tag_, rate_, o_.target, ranks_));
    std::ofstream(dir_ + "/attempts.log", std::ios::app)
        << fmt::format("{} attempt {} {}\n", utc_stamp(), attempt_, joined(resume));

    ChildCommand solver{mpirun_prefix(mpi_launch_here(p_.mpirun, ranks_)),
                        attempt_file("mpirun.log")};
    for (const std::string& w :
         {p_.liggghts, std::string("-in"), input, std::string("-var"), std::string("scripts"),
          p_.source_dir + "/input_scripts", std::string("-var"), std::string("packing"), dir_ + "/packing",
          std::string("-var"), std::string("out"), out_, std::string("-var"), std::string("target_strain"), o_.target,
          std::string("-var"), std::string("strain_rate"), rate_, std::string("-var"), std::string("dump_every"),
          o_.dump_every})
      solver.argv.push_back(w);
    solver.argv.insert(solver.argv.end(), resume.begin(), resume.end());
    for (const auto& vars : {o_.vars, c_.vars})
      for (const auto& [name, value] : vars) solver.argv.insert(solver.argv.end(), {"-var", name, value});
    for (const std::string& w : {std::string("-log"), attempt_file("liggghts.log"), std::string("-screen"),
                                 attempt_file("screen")})
      solver.argv.push_back(w);

    CaseTiming t = read_timing(dir_);
    start_solver(t, now_s());
    write_timing(dir_, t);
    const pid_t pid = start_child(solver);
    // Progress lines every --poll seconds; the time between them goes to the stage the
    // run is in.
    const pid_t monitor = start_child({{tool_, "monitor", dir_, "--run", out_, "--name", c_.name, "--pid",
                                        std::to_string(pid), "--poll", o_.poll, "--target", o_.target},
                                       ""});
    const int rc = wait_child(pid);
    // The monitor ends with the solver (exit 0) or is stopped here (143); anything else
    // is a monitor that failed: the case's stage times and progress lines are not right.
    ::kill(monitor, SIGTERM);
    const int mrc = wait_child(monitor);
    if (stop_requested()) return 130;
    // The monitor split the attempt between the stages at poll resolution; make the two
    // add up to the attempt's wall time.
    t = read_timing(dir_);
    if (!t.solver_start) throw std::runtime_error(fmt::format("{}/timing.env: no solver-start before solver-end", dir_));
    settle_attempt(t, now_s() - *t.solver_start, run_stage(out_), consolidation_end(t, out_));
    write_timing(dir_, t);
    if (rc != 0) {
      say_solver_failed(dir_, c_.name, attempt_, rc);
      return 1;
    }
    if (mrc != 0 && mrc != 143) {
      warn(fmt::format("{} the progress monitor (fdem_case monitor --poll {}) failed (exit {}): not counted as finished",
                       tag_, o_.poll, mrc));
      return 1;
    }
    return 0;
  }

  int finish() {
    // After a resumed run NAME/run/shear.csv becomes the whole curve (the first
    // attempt's file is kept as NAME/run/shear.attempt1.csv).
    merge_case_attempts(dir_);
    CaseTiming t = read_timing(dir_);
    count_steps(t, dir_);
    write_timing(dir_, t);
    // After the count: the reference's consolidation is not this case's work.
    if (fs::exists(dir_ + "/consolidation_of_reference.csv") && !fs::exists(dir_ + "/run/consolidation.csv")) {
      fs::copy_file(dir_ + "/consolidation_of_reference.csv", dir_ + "/run/consolidation.csv.tmp",
                    fs::copy_options::overwrite_existing);
      fs::rename(dir_ + "/run/consolidation.csv.tmp", dir_ + "/run/consolidation.csv");
    }
    std::string eps;
    // A cyclic loading ends after its last cycle, near eps_a 0 (docs/loading_paths.md).
    if (setting(c_, "loading") == "cyclic") {
      const std::string cycles = dir_ + "/run/cycles.csv";
      if (!fs::exists(cycles) || fs::file_size(cycles) == 0) {
        warn(tag_ + " the cyclic loading ended without run/cycles.csv: not finished");
        return 1;
      }
      std::ifstream in(cycles);
      long lines = 0;
      for (std::string line; std::getline(in, line);) ++lines;
      eps = fmt::format("{} cycles", lines - 1);
    } else {
      const auto reached = final_axial_strain(dir_);
      eps = reached ? fmt::format("{}", *reached) : "none";
      if (!reached_target(reached, std::strtod(o_.target.c_str(), nullptr))) {
        warn(fmt::format("{} solver stopped at eps_a={} < {}: not finished", tag_, eps, o_.target));
        return 1;
      }
    }
    write_record("done");
    const std::string stamp = utc_stamp();
    fdem::write_file_atomically(dir_ + "/DONE", [&](std::ostream& f) { f << stamp << "\n"; });
    // The small results (curves, parameters, timings) go to RESULTS/NAME/, to be
    // committed as the case ends; the packing is reproducible from packing.json.
    publish_case(dir_, p_.results + "/" + c_.name);
    say(fmt::format("{} done: eps_a={}, {}", tag_, eps, timing_summary(read_timing(dir_))));
    return 0;
  }

  const StudyPlan& p_;
  const RunOptions& o_;
  const CaseLine& c_;
  const std::string rate_, tool_;
  const int ranks_;
  const std::string dir_, tag_;
  int attempt_ = 0;
  std::string out_;
};

int run_attempt(const StudyPlan& p, const PlannedCase& c, const std::string& case_tool, int ranks) {
  try {
    return Attempt(p, c, case_tool, ranks).run();
  } catch (const std::exception& e) {
    warn(fmt::format("[{}] {}", c.line.name, e.what()));
    return stop_requested() ? 130 : 1;
  }
}

// The rate case shears the very same packing as its reference (copied before it starts).
void take_reference_packing(const StudyPlan& p, const CaseLine& c) {
  const std::string dir = p.options.study + "/" + c.name, src = p.options.study + "/" + c.reference + "/packing";
  if (fs::exists(dir + "/packing/packing.json") || !fs::exists(src + "/packing.json")) return;
  fs::create_directories(dir);
  fs::remove_all(dir + "/packing.partial");
  fs::copy(src, dir + "/packing.partial", fs::copy_options::recursive);
  fs::rename(dir + "/packing.partial", dir + "/packing");
}

}  // namespace

int pack_case(const StudyPlan& p, const CaseLine& c, const std::string& out, const std::string& log) {
  ChildCommand gen{{p.fourier_gen, "pack", "--n", p.options.n_grains, "--d3", c.d3, "--seed", std::to_string(c.seed)},
                   log};
  gen.argv.insert(gen.argv.end(), c.pack.begin(), c.pack.end());
  gen.argv.insert(gen.argv.end(), {"--out", out});
  return run_child(gen);
}

std::vector<std::string> mpirun_prefix(const MpiLaunch& m) {
  if (m.no_mpi) return {};
  std::vector<std::string> w = {m.mpirun, "-np", std::to_string(m.ranks)};
  if (m.as_root) w.push_back("--allow-run-as-root");
  if (m.ranks > m.cpus) w.push_back("--oversubscribe");
  w.insert(w.end(), {"--bind-to", "none"});
  return w;
}

MpiLaunch mpi_launch_here(const std::string& mpirun, int ranks) {
  MpiLaunch m;
  const char* no_mpi = std::getenv("FDEM_NO_MPI");
  m.no_mpi = no_mpi && std::string(no_mpi) == "1";
  m.mpirun = mpirun;
  m.ranks = ranks;
  m.cpus = cpus();
  m.as_root = getuid() == 0;
  return m;
}

bool retry_on_fewer_ranks(int ranks, int retry_ranks) { return retry_ranks > 0 && retry_ranks < ranks; }

int run_planned_case(const StudyPlan& p, const PlannedCase& c, const std::string& case_tool, pid_t reference_job) {
  if (c.line.role == "rate") {
    // With --jobs > 1 the reference may still be consolidating: wait for its
    // consolidated state (or its end).
    const std::string state = p.options.study + "/" + c.line.reference + "/run/consolidated.restart";
    while (reference_job > 0 && process_alive(reference_job) && !fs::exists(state) && !stop_requested())
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    take_reference_packing(p, c.line);
  }
  const int ranks = std::stoi(p.options.ranks), retry = std::stoi(p.options.retry_ranks);
  const int rc = run_attempt(p, c, case_tool, ranks);
  if (rc != 1 || !retry_on_fewer_ranks(ranks, retry)) return rc;
  warn(fmt::format("[{}] retrying from its newest restart on {} rank(s), see docs/known_issues.md", c.line.name, retry));
  return run_attempt(p, c, case_tool, retry);
}

}  // namespace fdem::study
