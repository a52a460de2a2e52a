#include "postproc/study/sweep_case.h"

#include "postproc/study/case_attempt.h"
#include "postproc/study/child_process.h"
#include "postproc/study/run_options.h"
#include "postproc/study/runner_output.h"
#include "postproc/study/study_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace fdem::study {
namespace fs = std::filesystem;
namespace {

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The strain rate of inertial number `i` at the study's d = 13 mm, rho = 2650, p = 1 MPa.
std::string rate_of_inertial(const std::string& i) {
  RunOptions o;
  o.inertial = i;
  return strain_rate_at(o, "1e6");
}

// `text` without commas, its first `n` characters.
std::string cell(std::string text, std::size_t n) {
  text.erase(std::remove(text.begin(), text.end(), ','), text.end());
  return text.substr(0, n);
}

// An exclusive lock on FILE (flock), held while the object lives.
class FileLock {
 public:
  explicit FileLock(const std::string& file) : fd_(::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644)) {
    if (fd_ < 0) throw std::runtime_error(fmt::format("{}: cannot be opened", file));
    while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  ~FileLock() { ::close(fd_); }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

bool same_field(const std::string& a, const std::string& b) {
  char *ea = nullptr, *eb = nullptr;
  const double x = std::strtod(a.c_str(), &ea), y = std::strtod(b.c_str(), &eb);
  const bool numbers = !a.empty() && !b.empty() && *ea == '\0' && *eb == '\0';
  return numbers ? x == y : a == b;
}

}  // namespace

const SweepKnob& sweep_knob(const std::string& name) {
  static const std::vector<SweepKnob> knobs = {
      {"circles", {"0.015", "0.005", "0.04", "0.08", "0.15", "0.3"}, "0.005"},  // ODEC d_min (x r0): larger = fewer circles
      {"dt_safety", {"0.3", "0.05", "0.1", "0.2", "0.35", "0.5", "0.7", "1.0"}, "0.05"},  // time step / critical step
      {"rate", {"6.7e-4", "3e-5", "1e-4", "3e-4", "2e-3", "1e-2"}, "3e-5"},  // inertial number I
      {"n_grains", {"400", "250", "1000", "2000", "4000", "8000"}, "8000"},
      {"servo_gain", {"240", "60", "120", "480", "960", "1920"}, "240"},  // shear servo gain (1/s), servo_every 2
      {"damping_shear", {"0", "0.02", "0.05", "0.1", "0.2"}, "0"},
      {"skin", {"1e-3", "2.5e-4", "5e-4", "2e-3", "4e-3"}, "1e-3"},  // neighbour skin (m)
      {"integrator", {"2", "3"}, "3"},  // body dimension: rigid2d, multisphere
      {"ranks", {"1", "4", "8"}, "1"},    // MPI ranks of one case
  };
  for (const auto& k : knobs)
    if (k.name == name) return k;
  throw std::invalid_argument(fmt::format("unknown knob '{}'", name));
}

SweepSettings sweep_settings(const std::string& knob, const std::string& value, const std::string& n_grains) {
  sweep_knob(knob);
  SweepSettings s;
  s.n_grains = n_grains;
  s.vars = {{"strain_rate", rate_of_inertial("6.7e-4")}};
  // More circles per grain make the sample stiffer faster than they shorten the time
  // step, and the shear servo's loop gain grows with both: at d_min 0.005 the default
  // gain 240 oscillates (results/speed_accuracy/circles_servo240.csv). The servo_gain
  // sweep found the results unchanged from 60 to 960, so this knob runs every value at 120.
  if (knob == "circles") {
    s.d_min = value;
    s.vars.emplace_back("servo_gain_shear", "120");
  }
  // The shear servo's gain follows the step (servo_gain_shear 0 = 48/dt_safety, a
  // constant loop gain per update); with G fixed at 240 the servo alone oscillated from
  // 0.35 on (results/speed_accuracy/dt_safety_servo240.csv), which hid the integration's limit.
  if (knob == "dt_safety") s.vars.emplace_back("dt_safety", value);
  // The rate knob charts what the results lose up to I = 1e-2, so its runs are not
  // stopped by the quasi-static guard (fix fdem/quasistatic, default limit 1e-2).
  if (knob == "rate") s.vars = {{"strain_rate", rate_of_inertial(value)}, {"max_inertial", "0.1"}};
  if (knob == "n_grains") s.n_grains = value;
  if (knob == "servo_gain") s.vars.emplace_back("servo_gain_shear", value);
  if (knob == "damping_shear") s.vars.emplace_back("damping_shear", value);
  if (knob == "skin") s.vars.emplace_back("skin", value);
  // The study's size: the tolerance is the 2000-grain seed scatter, so the comparison is
  // made at 2000 grains (paired by seed: the same packing for both integrators).
  if (knob == "integrator") {
    s.n_grains = "2000";
    s.vars.emplace_back("integrator", value == "3" ? "multisphere" : "rigid2d");
  }
  // Scale-out is LIGGGHTS's domain decomposition: its results must be those of 1 rank
  // within the realisations' scatter, at a size where a cell has room for 8 subdomains.
  if (knob == "ranks") {
    s.n_grains = "8000";
    s.ranks = std::stoi(value);
  }
  return s;
}

std::string pack_failure_status(const std::string& pack_log) {
  // The generator refuses what it cannot represent (too few circles to keep the shape).
  if (pack_log.find("keeps too little of its shape") != std::string::npos) return "refused: too few circles";
  std::istringstream in(pack_log);
  std::string first;
  for (std::string line; std::getline(in, line);) {
    std::string lower = line;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return std::tolower(ch); });
    if (lower.find("error") != std::string::npos) {
      first = line;
      break;
    }
  }
  return "pack failed: " + cell(first, 60);
}

std::string solver_failure_status(const std::string& err) {
  const auto has = [&](const char* s) { return err.find(s) != std::string::npos; };
  if (err.empty()) return "killed or timed out";
  if (has("exceeds the critical step")) return "unstable: dt above critical";
  if (has("oscillates")) return "servo oscillation";
  if (has("not quasi-static")) return "not quasi-static";
  if (has("Lost atoms") || has("lost") || has("Lost")) return "lost body";
  if (has("Neighbor list overflow") || has("Out of range atoms") || has("diverged")) return "unstable";
  if (has("did not converge")) return "consolidation did not converge";
  return "error: " + cell(err.rfind("ERROR: ", 0) == 0 ? err.substr(7) : err, 80);
}

std::optional<LoopTime> last_loop_time(const std::string& log_text) {
  std::optional<LoopTime> last;
  std::istringstream in(log_text);
  for (std::string line; std::getline(in, line);) {
    if (line.find("Loop time") == std::string::npos) continue;
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    last = LoopTime{w.size() > 3 ? w[3] : "", w.size() > 8 ? w[8] : ""};
  }
  return last;
}

std::string awk_print(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) return fmt::format("{}", static_cast<long long>(v));
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

bool sweep_csv_has_case(const std::string& csv_text, const std::vector<std::string>& key) {
  std::istringstream in(csv_text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string x; std::getline(cells, x, ',');) f.push_back(x);
    bool all = f.size() >= key.size();
    for (std::size_t i = 0; all && i < key.size(); ++i) all = same_field(f[i], key[i]);
    if (all) return true;
  }
  return false;
}

void run_sweep_case(const SweepCase& c) {
  const SweepSettings s = sweep_settings(c.knob, c.value, c.n_grains);
  const std::string tag = fmt::format("[{}={} d3={} seed={}]", c.knob, c.value, c.d3, c.seed);
  const std::string dir = fmt::format("{}/{}/{}/d3_{}_seed{}", c.out, c.knob, c.value, c.d3, c.seed);
  const std::string pk = fmt::format("{}/packings/n{}_d3_{}_seed{}_dmin{}", c.out, s.n_grains, c.d3, c.seed, s.d_min);
  const std::string csv = c.csv_dir + "/" + c.knob + ".csv";
  if (fs::exists(dir + "/ROW")) return;
  // A case the committed CSV already has (run on another machine, whose OUT is gone) is
  // not run again: the CSV is the sweep's state.
  if (fs::exists(csv) && sweep_csv_has_case(text_of(csv), {c.knob, c.value, c.d3, c.seed, s.n_grains})) {
    say(fmt::format("{} in {} already: skipped", tag, csv));
    return;
  }
  fs::create_directories(c.out + "/packings");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string status = "ok";
  {
    // Two cases running at once may need the same packing: one makes it, the other waits.
    FileLock lock(pk + ".lock");
    if (!fs::exists(pk + "/packing.json")) {
      fs::remove_all(pk);
      if (run_child({{c.build + "/fourier_gen/fourier_gen", "pack", "--n", s.n_grains, "--d3", c.d3, "--seed", c.seed,
                      "--d-min", s.d_min, "--out", pk},
                     pk + ".log"}) != 0)
        status = pack_failure_status(text_of(pk + ".log"));
    }
  }
  // The process's real and CPU seconds, to correct the loop time for other load on the
  // machine below.
  std::optional<double> share;
  if (status == "ok") {
    ChildCommand solver{{"timeout", "7200"}, "/dev/null", c.source_dir};
    if (s.ranks > 1) {
      const char* mpirun = std::getenv("FDEM_MPIRUN");
      const MpiLaunch m = mpi_launch_here(mpirun && *mpirun ? mpirun : "mpirun", s.ranks);
      if (m.no_mpi)
        throw std::invalid_argument(fmt::format("sweep case {} {}: FDEM_NO_MPI=1 cannot run {} ranks", c.knob,
                                                c.value, s.ranks));
      const auto mpi = mpirun_prefix(m);
      solver.argv.insert(solver.argv.end(), mpi.begin(), mpi.end());
    }
    solver.argv.insert(solver.argv.end(), {c.build + "/liggghts_plugin/liggghts_fdem", "-in", "input_scripts/in.biaxial",
                                           "-var", "packing", pk, "-var", "out", dir + "/run", "-var", "target_strain",
                                           c.target, "-var", "restart_every", "100000000"});
    for (const auto& [name, value] : s.vars) solver.argv.insert(solver.argv.end(), {"-var", name, value});
    solver.argv.insert(solver.argv.end(), {"-log", dir + "/log", "-screen", dir + "/screen"});
    ChildCpu cpu;
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = run_child(solver, cpu);
    const double real = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string times = fmt::format("{:.3f} {:.3f} {:.3f}", real, cpu.user_s, cpu.system_s);
    std::ofstream(dir + "/time") << times << "\n";
    // Read back as written, the three decimals of bash's `time`.
    double r = 0, u = 0, y = 0;
    std::istringstream(times) >> r >> u >> y;
    // Several ranks: the loop time as it is (more ranks than cores share them: a
    // correctness run, whose cost is not the decomposition's).
    if (r > 0 && s.ranks == 1) share = std::stod(awk_print(std::min(1.0, (u + y) / r)));
    // What failed: the first LIGGGHTS error, named by its kind. An error found on one
    // rank (error->one, e.g. a neighbour-list overflow) is printed to the screen only.
    if (rc != 0) {
      std::string err;
      for (const std::string& f : {dir + "/log", dir + "/screen"}) {
        std::istringstream in(text_of(f));
        for (std::string line; err.empty() && std::getline(in, line);)
          if (line.rfind("ERROR", 0) == 0) err = line;
      }
      status = solver_failure_status(err);
    }
  }
  // The results by name (fdem_metrics), and how often sigma_xx left 1 MPa +- 5 %.
  std::string metrics = "nan,nan,nan,nan,nan,nan";
  if (fs::exists(dir + "/run/shear.csv")) {
    int rc = 0;
    std::string line = child_stdout({c.build + "/postproc/fdem_metrics", "--residual-fraction", "0.5", "--no-header",
                                     "--columns",
                                     "peak_qp,post_peak_qp,max_contraction,final_eps_v,mb_plateau,peak_ac,lateral_off_target",
                                     dir + "/run/shear.csv"},
                                    rc);
    while (!line.empty() && line.back() == '\n') line.pop_back();
    if (rc == 0) {
      const auto comma = line.rfind(',');
      const double off = std::strtod(line.substr(comma + 1).c_str(), nullptr);
      metrics = line.substr(0, comma);
      // sigma_xx outside 1 MPa +- 5 % in more than 5 % of the rows: the servo lost the
      // target. A single row is the collapse of a (crystallised) sample, which the servo
      // follows a row later: physics, not a failed control.
      if (status == "ok" && off > 0.05) status = "servo off target";
    }
  }
  // Shear wall time on an otherwise idle machine: LIGGGHTS's loop time of the shear run
  // times the share of the run's wall time the process really had the CPU (a 1-rank job:
  // 0.99 on an idle machine; the machine's other jobs would otherwise enter the cost).
  std::string wall, steps;
  if (const auto loop = last_loop_time(text_of(dir + "/log"))) {
    wall = awk_print(std::strtod(loop->seconds.c_str(), nullptr) * share.value_or(1.0));
    steps = loop->steps;
  }
  const std::string row = fmt::format("{},{},{},{},{},{},{},{},{},{}", c.knob, c.value, c.d3, c.seed, s.n_grains,
                                      s.ranks, steps.empty() ? "0" : steps, wall.empty() ? "nan" : wall, metrics,
                                      status);
  std::ofstream(dir + "/ROW") << row << "\n";
  {
    FileLock lock(c.out + "/.csv.lock");
    fs::create_directories(c.csv_dir);
    const bool fresh = !fs::exists(csv);
    std::ofstream f(csv, std::ios::app);
    if (fresh)
      f << "knob,value,d3,seed,n_grains,ranks,steps,wall_s,peak_qp,post_peak_qp,max_contraction,final_eps_v,"
           "mb_plateau,peak_ac,status\n";
    f << row << "\n";
    if (!f.flush()) throw std::runtime_error(fmt::format("{}: cannot be written", csv));
  }
  say(fmt::format("{} {}, {} s shear", tag, status, wall.empty() ? "?" : wall));
}

}  // namespace fdem::study
