#include "postproc/study/critical_state_line.h"

#include "postproc/study/report_numbers.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace fdem::study {

namespace {

namespace fs = std::filesystem;

std::string setting(const CaseTemplate& t, const std::string& name) {
  for (const auto& [k, v] : t.vars)
    if (k == name) return v;
  return "";
}

// What a series shares: the sample and every setting but the pressure and the servo's
// controls (servo_*), which only say how the pressure is held: a case list may give one
// pressure its own gain (the servo's loop gain scales with the modulus over p) and stay
// on the line of the others.
std::string sample_key(const CaseTemplate& t) {
  std::string key = t.d3 + "|" + t.role + "|" + t.rate_factor + "|";
  for (const auto& w : t.pack) key += w + " ";
  key += "|";
  for (const auto& [k, v] : t.vars)
    if (k != "pressure" && k.rfind("servo_", 0) != 0) key += k + "=" + v + " ";
  return key;
}

// κ of a case from its packing (mean diameter radius_min + radius_max, thickness).
double stiffness_of(const StudyCase& c, double kn, double p) {
  std::ifstream in(fs::path(c.dir) / "packing" / "packing.json");
  if (!in || !(p > 0)) return NAN;
  try {
    const auto j = nlohmann::json::parse(in);
    const double d = j.at("generator").at("radius_min").get<double>() + j.at("generator").at("radius_max").get<double>();
    return stiffness_number(kn, p, d, j.at("thickness").get<double>());
  } catch (const nlohmann::json::exception&) {
    return NAN;
  }
}


}  // namespace

std::vector<CriticalStateSeries> critical_state_series(const StudySpec& spec, const std::vector<CaseGroup>& groups,
                                                       double kn, const CriticalStateCriteria& criteria) {
  std::map<std::string, std::vector<std::size_t>> by_sample;
  std::vector<std::string> order;
  for (std::size_t i = 0; i < spec.cases.size() && i < groups.size(); ++i) {
    const CaseTemplate& t = spec.cases[i];
    const std::string loading = setting(t, "loading");
    if (!loading.empty() && loading != "drained") continue;
    const std::string key = sample_key(t);
    if (!by_sample.count(key)) order.push_back(key);
    by_sample[key].push_back(i);
  }
  std::vector<CriticalStateSeries> out;
  for (const std::string& key : order) {
    const auto& members = by_sample[key];
    std::set<std::string> pressures;
    for (std::size_t i : members) pressures.insert(setting(spec.cases[i], "pressure"));
    if (pressures.size() < 2) continue;
    CriticalStateSeries s;
    std::vector<double> x, e, m;
    std::set<std::string> reached_pressures;
    for (std::size_t i : members) {
      s.label += (s.label.empty() ? "" : ", ") + groups[i].label;
      const std::string own_kn = setting(spec.cases[i], "kn");
      const double case_kn = own_kn.empty() ? kn : std::stod(own_kn);
      for (const StudyCase* c : groups[i].cases) {
        CriticalStatePoint pt;
        pt.c = c;
        pt.group = groups[i].label;
        const auto& t = c->shear;
        if (t.has("eps_a") && t.has("eps_v") && t.has("q_over_p") && t.has("p"))
          pt.cs = estimate_critical_state(t.col("eps_a"), t.col("eps_v"), t.col("q_over_p"), t.col("p"), criteria);
        pt.void_ratio = void_ratio(c->metrics.solid_fraction_initial, pt.cs.eps_v);
        pt.stiffness_number = stiffness_of(*c, case_kn, pt.cs.p);
        if (pt.cs.reached && std::isfinite(pt.void_ratio)) {
          x.push_back(std::log(pt.cs.p / 1e6));
          e.push_back(pt.void_ratio);
          m.push_back(pt.cs.q_over_p);
          reached_pressures.insert(setting(spec.cases[i], "pressure"));
        }
        s.points.push_back(pt);
      }
    }
    s.m = sample_stats(m);
    // The seeds of one pressure scatter in e with almost no spread in ln p: a slope through
    // them alone is noise, so the line needs cases at two pressures.
    s.line = reached_pressures.size() >= 2 ? fit_slope(x, e) : fit_slope({}, {});
    out.push_back(std::move(s));
  }
  return out;
}

std::string critical_state_markdown(const std::vector<CriticalStateSeries>& series,
                                    const CriticalStateCriteria& c) {
  if (series.empty()) return "";
  std::string md = fmt::format(
      "## The critical state\n\n"
      "A case has reached the critical state when, over the last Δε_a = {} of its curve, the least-squares "
      "slopes of ε_v and of q/p against ε_a are both small: |dε_v/dε_a| < {} and |d(q/p)/dε_a| < {}. Its "
      "critical p, q/p and void ratio e = (1 − φ)/φ are the means over that window. Over the cases of a sample "
      "that reached it: M = q/p with its 95 % t-interval, and the line e = e_1MPa − λ ln(p / 1 MPa) by least "
      "squares with λ's 95 % t-interval. κ = k_n/(p d t): grains are rigid against the pressure above {:.0f}.\n\n",
      c.window, c.max_dilatancy, c.max_stress_ratio_rate, kRigidGrainStiffnessNumber);
  for (const auto& s : series) {
    md += fmt::format("**{}**: M = {} {} (n = {}); λ = {} {}, e_1MPa = {} (n = {}).\n\n", s.label, report_number(s.m.mean),
                      report_interval(s.m.low, s.m.high), s.m.n, report_number(s.lambda()), report_interval(-s.line.high, -s.line.low),
                      report_number(s.line.intercept), s.line.n);
    if (s.m.n > 0 && s.line.n == 0)
      md += "No line: the cases that reached the critical state share one pressure.\n\n";
    md += "| case | seed | p (MPa) | q/p | e | dε_v/dε_a | d(q/p)/dε_a | critical state | κ |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    std::vector<std::string> soft;
    for (const auto& pt : s.points) {
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", pt.group, pt.c->seed, report_number(pt.cs.p / 1e6),
                        report_number(pt.cs.q_over_p), report_number(pt.void_ratio), report_number(pt.cs.dilatancy), report_number(pt.cs.stress_ratio_rate),
                        pt.cs.rows == 0 ? "curve too short" : pt.cs.reached ? "reached" : "not reached",
                        std::isfinite(pt.stiffness_number) ? fmt::format("{:.0f}", pt.stiffness_number) : "n/a");
      if (pt.stiffness_number < kRigidGrainStiffnessNumber) soft.push_back(pt.c->name);
    }
    if (!soft.empty()) {
      md += "\n**Warning:** κ below the rigid-grain regime in ";
      for (std::size_t i = 0; i < soft.size(); ++i) md += (i ? ", " : "") + soft[i];
      md += ": the contacts' deflection is no longer small against the grains, and the result depends on k_n.\n";
    }
    md += "\n";
  }
  return md;
}

}  // namespace fdem::study
