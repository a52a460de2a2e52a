#include "postproc/study/case_timing.h"

#include "postproc/study/case_csv.h"
#include "postproc/study/csv_columns.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <sys/stat.h>

namespace fdem::study {
namespace fs = std::filesystem;
namespace {

// The CSV at `path` (or its .part), nullopt if there is none or it has no header yet.
std::optional<CsvColumns> read_if_there(const std::string& path) {
  const std::string live = live_csv(path);
  std::error_code ec;
  const auto size = fs::file_size(live, ec);
  if (ec || size == 0) return std::nullopt;
  return read_csv_columns(live);
}

std::optional<double> last_of(const std::optional<CsvColumns>& c, const char* col) {
  if (!c || c->rows() == 0 || !c->has(col)) return std::nullopt;
  const double v = c->col(col).back();
  if (std::isnan(v)) return std::nullopt;
  return v;
}

}  // namespace

const char* stage_name(Stage s) { return s == Stage::shear ? "shear" : "consolidate"; }

Stage run_stage(const std::string& run_dir) {
  const auto shear = read_if_there((fs::path(run_dir) / "shear.csv").string());
  return shear && shear->rows() > 0 ? Stage::shear : Stage::consolidate;
}

void add_stage_time(CaseTiming& t, Stage stage, double s) {
  JsonNumber& n = stage == Stage::shear ? t.shear_s : t.consolidate_s;
  n = JsonNumber::fixed3(n.value() + s);
}

void add_pack_time(CaseTiming& t, double s) { t.pack_s = JsonNumber::fixed3(t.pack_s.value() + s); }

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::optional<double> consolidation_end(const CaseTiming& t, const std::string& run_dir) {
  struct stat st {};
  if (!t.solver_start || ::stat((fs::path(run_dir) / "consolidated.restart").c_str(), &st) != 0)
    return std::nullopt;
  const double written = static_cast<double>(st.st_mtim.tv_sec) + 1e-9 * static_cast<double>(st.st_mtim.tv_nsec);
  if (written < *t.solver_start) return std::nullopt;
  return written;
}

void start_solver(CaseTiming& t, double now) {
  t.solver_start = now;
  t.solver_consolidate_s0 = t.consolidate_s;
  t.solver_shear_s0 = t.shear_s;
}

void settle_attempt(CaseTiming& t, double wall, Stage stage_at_end, std::optional<double> consolidated_at) {
  if (!t.solver_start) throw std::logic_error("settle_attempt: no solver attempt was started");
  const double c0 = t.solver_consolidate_s0.value(), s0 = t.solver_shear_s0.value();
  if (stage_at_end == Stage::shear) {
    const double dc = consolidated_at ? std::clamp(*consolidated_at - *t.solver_start, 0.0, wall)
                                      : t.consolidate_s.value() - c0;
    t.consolidate_s = JsonNumber::fixed3(c0 + dc);
    t.shear_s = JsonNumber::fixed3(s0 + wall - dc);
  } else
    t.consolidate_s = JsonNumber::fixed3(c0 + wall);
  t.solver_start.reset();
  t.solver_consolidate_s0 = t.solver_shear_s0 = JsonNumber();
}

void count_steps(CaseTiming& t, const std::string& case_dir) {
  const fs::path run = fs::path(case_dir) / "run";
  const auto cons = read_if_there((run / "consolidation.csv").string());
  const auto shear = read_if_there((run / "shear.csv").string());
  t.consolidate_steps = std::llround(last_of(cons, "step").value_or(0));
  t.shear_steps = 0;
  if (shear && shear->rows() > 0 && shear->has("step"))
    t.shear_steps = std::llround(shear->col("step").back() - shear->col("step").front());
}

std::optional<double> final_axial_strain(const std::string& case_dir) {
  return last_of(read_if_there((fs::path(case_dir) / "run" / "shear.csv").string()), "eps_a");
}

bool reached_target(std::optional<double> eps, double target) { return eps && *eps >= 0.999 * target; }

std::string progress_line(const ProgressPoll& p) {
  const double rate = p.prev_step && p.dt > 0 ? static_cast<double>(p.step - *p.prev_step) / p.dt : 0.0;
  std::string msg = fmt::format("[{}] {:<11} step {:9d}  {:7.0f} steps/s", p.name, stage_name(p.stage), p.step, rate);
  if (p.stage == Stage::consolidate) {
    if (p.p) msg += fmt::format("  p {:.4g} Pa", *p.p);
    if (p.stress_error) msg += fmt::format("  stress error {:.3g}", *p.stress_error);
  }
  if (p.stage == Stage::shear && p.eps) {
    msg += fmt::format("  eps_a {:.4f} / {:.3f}", *p.eps, p.target);
    if (p.q_over_p) msg += fmt::format("  q/p {:.3f}", *p.q_over_p);
    if (p.prev_eps && *p.eps > *p.prev_eps) {
      const double eta = (p.target - *p.eps) / ((*p.eps - *p.prev_eps) / (p.t - p.t_prev_eps));
      msg += fmt::format("  ETA {}h{:02d}m", static_cast<long long>(eta / 3600),
                         static_cast<long long>(std::fmod(eta, 3600.0) / 60));
    }
  }
  return msg;
}

ProgressPoll poll_run(MonitorState& s, const std::string& run_dir, double now) {
  const double dt = now - s.t_prev;
  s.t_prev = now;
  const fs::path run(run_dir);
  ProgressPoll p;
  p.name = s.name;
  p.dt = dt;
  p.t = now;
  p.target = s.target;
  p.prev_step = s.prev_step;
  p.prev_eps = s.prev_eps;
  p.t_prev_eps = s.t_prev_eps;
  std::optional<double> step;
  const auto shear = read_if_there((run / "shear.csv").string());
  if (shear && shear->rows() > 0) {
    p.stage = Stage::shear;
    step = last_of(shear, "step");
    p.eps = last_of(shear, "eps_a");
    p.q_over_p = last_of(shear, "q_over_p");
  } else {
    const auto cons = read_if_there((run / "consolidation.csv").string());
    step = last_of(cons, "step");
    p.p = last_of(cons, "p");
    p.stress_error = last_of(cons, "stress_error");
  }
  p.step = std::llround(step.value_or(0));
  s.prev_step = step ? std::optional<long long>(p.step) : std::nullopt;
  if (p.eps && p.eps != s.prev_eps) {
    s.prev_eps = p.eps;
    s.t_prev_eps = now;
  }
  return p;
}

std::string monitor_poll(MonitorState& s, const std::string& case_dir, const std::string& run_dir, double now) {
  const ProgressPoll p = poll_run(s, run_dir, now);
  CaseTiming t = read_timing(case_dir);
  add_stage_time(t, p.stage, p.dt);
  write_timing(case_dir, t);
  return progress_line(p);
}

std::string timing_summary(const CaseTiming& t) {
  return fmt::format("consolidate {}s / {} steps, shear {}s / {} steps", t.consolidate_s.text(), t.consolidate_steps,
                     t.shear_s.text(), t.shear_steps);
}

}  // namespace fdem::study
