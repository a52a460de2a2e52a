#include "liggghts_plugin/run_settings.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace fdem {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

SettingRule positive(std::string name, std::string meaning) {
  return {std::move(name), false, 0.0, kInf, true, true, std::move(meaning)};
}
SettingRule non_negative(std::string name, std::string meaning) {
  return {std::move(name), false, 0.0, kInf, false, true, std::move(meaning)};
}
SettingRule interval(std::string name, double lo, double hi, bool lo_open, bool hi_open,
                     std::string meaning) {
  return {std::move(name), false, lo, hi, lo_open, hi_open, std::move(meaning)};
}
SettingRule count(std::string name, double lo, std::string meaning) {
  return {std::move(name), true, lo, kInf, false, true, std::move(meaning)};
}

std::string range_text(const SettingRule& r) {
  const auto num = [](double v) { return std::isinf(v) ? std::string("inf") : fmt::format("{:g}", v); };
  if (r.integer) return fmt::format("an integer >= {}", num(r.lo));
  return fmt::format("in {}{}, {}{}", r.lo_open ? '(' : '[', num(r.lo), num(r.hi),
                     r.hi_open ? ')' : ']');
}

// A whole-string number (no trailing text), or nothing.
std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}
}  // namespace

const std::vector<SettingRule>& biaxial_setting_rules() {
  static const std::vector<SettingRule> rules = {
      interval("target_strain", 0.0, 0.9, true, false, "axial strain at which the shear stops"),
      interval("strain_rate", 0.0, 100.0, true, false, "axial strain rate of the shear (1/s)"),
      interval("max_inertial", 0.0, 1.0, true, false, "largest inertial number of the shear"),
      positive("pressure", "confining stress (Pa)"),
      positive("servo_gain", "consolidation servo gain (1/s)"),
      non_negative("servo_gain_shear", "shear servo gain (1/s), 0 = 48/dt_safety"),
      positive("servo_max_rate", "consolidation servo rate limit (1/s)"),
      positive("servo_max_rate_shear", "shear servo rate limit (1/s)"),
      non_negative("servo_integral_time", "PI integral time of the shear servo (s)"),
      count("stress_every", 1, "consolidation CSV and rotation interval (steps)"),
      count("servo_every", 1, "servo interval (steps)"),
      positive("kn", "normal contact stiffness (N/m)"),
      interval("kt_over_kn", 0.0, 2.0, true, false, "tangential over normal stiffness"),
      non_negative("gamma_n", "dashpot per unit effective mass (1/s)"),
      non_negative("mu_consolidation", "friction coefficient of the consolidation"),
      non_negative("mu_shear", "friction coefficient of the shear"),
      interval("damping_consolidation", 0.0, 1.0, false, true, "global damping of the consolidation"),
      interval("damping_shear", 0.0, 1.0, false, true, "global damping of the shear"),
      interval("tol_stress", 0.0, 1.0, true, true, "consolidation stress tolerance"),
      interval("tol_unbalanced", 0.0, 1.0, true, true, "consolidation unbalanced-force tolerance"),
      count("consolidation_block", 1, "steps between consolidation checks"),
      count("consolidation_max_blocks", 1, "most consolidation blocks"),
      non_negative("dt", "time step (s), 0 = dt_safety times the critical step"),
      interval("dt_safety", 0.0, 1.0, true, false, "time step over the critical step"),
      interval("skin", 0.0, 0.01, true, false, "neighbour-list skin (m)"),
      count("dtcrit_min_contacts", 1, "contacts assumed per body in the critical step"),
      count("output_every", 1, "shear CSV interval (steps)"),
      count("thermo_every", 1, "thermo interval (steps)"),
      count("restart_every", 1, "restart file interval (steps)"),
      count("dump_every", 0, "micromechanics dump interval (steps), 0 = none"),
  };
  return rules;
}

std::optional<std::string> setting_error(const SettingRule& r, const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return fmt::format("setting {} = '{}' ({}): {}; allowed: {}", r.name, text, r.meaning, why,
                       range_text(r));
  };
  const std::optional<double> v = parse_number(text);
  if (!v) return bad("not a number");
  if (r.integer && *v != std::floor(*v)) return bad("not an integer");
  const bool below = r.lo_open ? !(*v > r.lo) : !(*v >= r.lo);
  const bool above = r.hi_open ? !(*v < r.hi) : !(*v <= r.hi);
  if (below || above) return bad("out of range");
  return std::nullopt;
}

std::vector<std::string> check_biaxial_settings(
    const std::function<std::optional<std::string>(const std::string&)>& lookup) {
  std::vector<std::string> errors;
  for (const SettingRule& r : biaxial_setting_rules())
    if (const auto text = lookup(r.name))
      if (auto e = setting_error(r, *text)) errors.push_back(*e);
  if (!errors.empty()) return errors;
  // The consolidation checks its criterion at the end of each block, on values of the
  // CSV rows and the servo: the block must end on a step where both were evaluated.
  const auto block = lookup("consolidation_block");
  if (block)
    for (const char* every : {"stress_every", "servo_every"})
      if (const auto e = lookup(every)) {
        const long b = std::lround(*parse_number(*block)), n = std::lround(*parse_number(*e));
        if (b % n != 0)
          errors.push_back(fmt::format("setting consolidation_block = {} must be a multiple of "
                                       "{} = {}", b, every, n));
      }
  return errors;
}

}  // namespace fdem
