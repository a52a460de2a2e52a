#include "liggghts_plugin/run_settings.h"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>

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
// LIGGGHTS reads these as int (run, thermo, every, ...).
SettingRule count(std::string name, double lo, std::string meaning) {
  return {std::move(name), true, lo, double(INT_MAX), false, false, std::move(meaning)};
}
SettingRule choice(std::string name, std::vector<std::string> choices, std::string meaning) {
  return {std::move(name), false, 0.0, 0.0, false, false, std::move(meaning), std::move(choices)};
}

std::string joined(const std::vector<std::string>& words, const char* sep) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : sep) + w;
  return s;
}

std::string range_text(const SettingRule& r) {
  const auto num = [](double v) { return std::isinf(v) ? std::string("inf") : fmt::format("{:g}", v); };
  if (!r.choices.empty()) return "one of " + joined(r.choices, ", ");
  if (r.integer) return fmt::format("an integer in [{:.0f}, {:.0f}], in digits", r.lo, r.hi);
  return fmt::format("in {}{}, {}{}", r.lo_open ? '(' : '[', num(r.lo), num(r.hi),
                     r.hi_open ? ')' : ']');
}

// A whole-string finite number written as LIGGGHTS reads numbers (digits, sign, point,
// exponent: no hexadecimal, no spaces, no "inf"), or nothing.
std::optional<double> parse_number(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string::npos) return std::nullopt;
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
      non_negative("servo_loose_rate", "consolidation strain rate before the sample carries load (1/s), 0 = off"),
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
      non_negative("tol_creep", "consolidation volume-strain rate bound (1/s), 0 = none"),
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
      count("vtk_every", 0, "ParaView series interval (steps), 0 = none"),
      // Each names an include file of input_scripts/ (in.fdem_integrator_<X> is included
      // for what fdem/integrator chooses, auto among them; spheres is the old spelling of
      // discs, which it chooses then); a name without its file was an error of LIGGGHTS's
      // include, on the screen only, after the packing was read.
      choice("integrator", {"auto", "discs", "rigid2d", "multisphere", "spheres"},
             "integrator of the grains"),
      choice("contact_loop", {"lean", "packaged"}, "force loop of the contacts"),
      choice("neighbor_trigger", {"lammps", "affine"}, "when the neighbour lists are rebuilt"),
      choice("neighbor_stencil", {"planar", "full"}, "bins a neighbour-list build walks"),
      // Include files too: in.fdem_loading_<loading>, in.fdem_lateral_<cyclic_drainage>.
      choice("loading", {"drained", "undrained", "cyclic"}, "loading path of the shear"),
      choice("cyclic_drainage", {"drained", "undrained"}, "lateral axis of the cyclic loading"),
      interval("cyclic_amplitude", 0.0, 0.5, true, false, "axial strain amplitude of the cycles"),
      count("cyclic_cycles", 1, "number of strain cycles"),
  };
  return rules;
}

std::optional<std::string> setting_error(const SettingRule& r, const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return fmt::format("setting {} = '{}' ({}): {}; allowed: {}", r.name, text, r.meaning, why,
                       range_text(r));
  };
  if (!r.choices.empty()) {
    if (std::find(r.choices.begin(), r.choices.end(), text) == r.choices.end()) return bad("not one of the choices");
    return std::nullopt;
  }
  const std::optional<double> v = parse_number(text);
  if (!v) return bad("not a number");
  // LIGGGHTS reads a count with its integer parser: "2e3" and "2000.0" are refused there.
  if (r.integer && (*v != std::floor(*v) || text.find_first_not_of("0123456789") != std::string::npos))
    return bad("not an integer written in digits");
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

std::string closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const std::string& c : candidates) {
    // Levenshtein distance, one row at a time.
    std::vector<std::size_t> row(c.size() + 1);
    for (std::size_t j = 0; j <= c.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= name.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= c.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (name[i - 1] == c[j - 1] ? 0 : 1)});
        diag = up;
      }
    }
    if (row[c.size()] < best_d) best_d = row[c.size()], best = c;
  }
  return best;
}

std::vector<std::string> check_command_line_variables(const std::vector<VariableGiven>& given,
                                                      const std::vector<VariableGiven>& defined) {
  std::vector<std::string> names;  // the script's, each once, in order
  for (const VariableGiven& d : defined)
    if (std::find(names.begin(), names.end(), d.name) == names.end()) names.push_back(d.name);
  const auto quoted = [](const std::vector<std::string>& values) {
    std::string s;
    for (const std::string& v : values) s += (s.empty() ? "'" : " '") + v + "'";
    return s;
  };
  std::vector<std::string> errors;
  std::set<std::string> seen;
  for (const VariableGiven& g : given) {
    if (!seen.insert(g.name).second) continue;  // reported with its first occurrence
    const std::string head = fmt::format("-var {} {}", g.name, quoted(g.values));
    if (g.name == "thickness" || g.name == "density") {
      errors.push_back(fmt::format("{}: the sample's {} is the packing's (packing.json, which fdem/insert "
                                   "records; docs/fix_fdem_packing.md), not a setting: the packing's value "
                                   "is used and this one would be ignored; remove it",
                                   head, g.name == "thickness" ? "thickness" : "grain density"));
      continue;
    }
    if (std::find(names.begin(), names.end(), g.name) == names.end()) {
      const std::string near = closest_name(g.name, names);
      errors.push_back(fmt::format("{}: the input script has no setting {}{}, so the value would be ignored",
                                   head, g.name, near.empty() ? "" : " (the closest is " + near + ")"));
      continue;
    }
    std::vector<std::string> all;
    std::size_t times = 0;
    for (const VariableGiven& h : given)
      if (h.name == g.name) {
        ++times;
        all.push_back(quoted(h.values));
      }
    if (times > 1)
      errors.push_back(fmt::format("-var {} given {} times ({}): LIGGGHTS takes the first and ignores the "
                                   "others; give it once", g.name, times, joined(all, ", ")));
    for (const VariableGiven& h : given)
      if (h.name == g.name && h.values.size() != 1)
        errors.push_back(fmt::format("-var {} {}: {} values, a setting takes one", h.name, quoted(h.values),
                                     h.values.size()));
  }
  return errors;
}

}  // namespace fdem
