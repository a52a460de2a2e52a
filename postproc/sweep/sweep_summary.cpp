#include "postproc/sweep/sweep_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace fdem::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const SweepCase* find_case(const std::vector<SweepCase>& cases, double value, double d3, int seed) {
  for (const auto& c : cases)
    if (same_value(c.value, value) && same_value(c.d3, d3) && c.seed == seed) return &c;
  return nullptr;
}

}  // namespace

std::vector<SweepPoint> summarize_sweep(const std::vector<SweepCase>& cases, double reference, double strain,
                                        bool paired) {
  if (std::none_of(cases.begin(), cases.end(), [&](const SweepCase& c) { return same_value(c.value, reference); }))
    throw std::invalid_argument(fmt::format("sweep: no case at the reference value {}", reference));
  std::vector<SweepPoint> points;
  for (const auto& c : cases) {
    auto it = std::find_if(points.begin(), points.end(), [&](const SweepPoint& p) {
      return same_value(p.value, c.value) && same_value(p.d3, c.d3);
    });
    if (it == points.end()) {
      points.push_back({});
      it = points.end() - 1;
      it->value_text = c.value_text;
      it->value = c.value;
      it->d3 = c.d3;
    }
    ++it->n_cases;
    if (c.ok()) ++it->n_ok;
    else ++it->failures[c.status];
  }
  for (auto& p : points) {
    std::vector<double> cost;
    std::map<std::string, std::vector<double>> values, errors;
    for (const auto& c : cases) {
      if (!same_value(c.value, p.value) || !same_value(c.d3, p.d3) || !c.ok()) continue;
      cost.push_back(c.wall_s / strain);
      const SweepCase* ref = find_case(cases, reference, c.d3, c.seed);
      for (const auto& m : sweep_metrics()) {
        values[m].push_back(c.metric.at(m));
        if (ref && ref->ok()) errors[m].push_back(c.metric.at(m) - ref->metric.at(m));
      }
    }
    for (const auto& m : sweep_metrics()) {
      p.stats[m] = study::sample_stats(values[m]);
      p.error[m] = study::sample_stats(errors[m]);
    }
    p.cost_per_strain = cost.empty() ? kNaN : study::sample_stats(cost).mean;
  }
  if (!paired) {
    for (auto& p : points) {
      const auto ref = std::find_if(points.begin(), points.end(), [&](const SweepPoint& q) {
        return same_value(q.value, reference) && same_value(q.d3, p.d3);
      });
      for (const auto& m : sweep_metrics()) {
        study::SampleStats e;
        if (ref != points.end() && p.stats[m].n > 0 && ref->stats[m].n > 0) {
          e.n = std::min(p.stats[m].n, ref->stats[m].n);
          e.mean = p.stats[m].mean - ref->stats[m].mean;
          e.se = std::hypot(p.stats[m].se, ref->stats[m].se);
          e.sd = e.half_width = e.low = e.high = kNaN;
        }
        p.error[m] = e;
      }
    }
  }
  std::sort(points.begin(), points.end(), [](const SweepPoint& a, const SweepPoint& b) {
    return a.d3 != b.d3 ? a.d3 > b.d3 : a.value < b.value;
  });
  return points;
}

std::map<double, Tolerance> tolerance_from_size_sweep(const std::vector<SweepCase>& cases, int n_grains,
                                                      const std::string& from) {
  std::map<double, std::vector<double>> peak, post;
  for (const auto& c : cases)
    if (c.ok() && c.n_grains == n_grains) {
      peak[c.d3].push_back(c.metric.at("peak_qp"));
      post[c.d3].push_back(c.metric.at("post_peak_qp"));
    }
  std::map<double, Tolerance> out;
  for (const auto& [d3, v] : peak) {
    const auto sp = study::sample_stats(v), sr = study::sample_stats(post[d3]);
    if (sp.n < 3) continue;  // the sd of two seeds can be anything from 0 up
    out[d3] = {0.5 * sp.sd, 0.5 * sr.sd,
               fmt::format("half the sd of {} runs of {} grains ({})", sp.n, n_grains, from)};
  }
  return out;
}

std::optional<Tolerance> tolerance_from_pooled_scatter(const std::vector<SweepPoint>& points, double d3, int n,
                                                       int n_study) {
  double ss_peak = 0, ss_post = 0;
  int dof = 0, values = 0;
  for (const auto& p : points) {
    if (!same_value(p.d3, d3) || !p.all_ok() || p.stats.at("peak_qp").n < 2) continue;
    const auto& a = p.stats.at("peak_qp");
    const auto& b = p.stats.at("post_peak_qp");
    ss_peak += a.sd * a.sd * (a.n - 1);
    ss_post += b.sd * b.sd * (b.n - 1);
    dof += a.n - 1;
    ++values;
  }
  if (values < 2) return std::nullopt;
  const double scale = std::sqrt(static_cast<double>(n) / n_study);
  return Tolerance{0.5 * scale * std::sqrt(ss_peak / dof), 0.5 * scale * std::sqrt(ss_post / dof),
                   fmt::format("half the seed sd of {} grains pooled over {} values ({} degrees of freedom), "
                               "scaled by sqrt({}/{})",
                               n, values, dof, n, n_study)};
}

ErrorVerdict error_verdict(const study::SampleStats& e, double tolerance) {
  if (std::abs(e.mean) < tolerance) return ErrorVerdict::within;
  if (!std::isnan(e.half_width) && e.n >= 2 && std::abs(e.mean) - e.half_width > tolerance)
    return ErrorVerdict::beyond;
  return ErrorVerdict::not_resolved;
}

const char* verdict_name(ErrorVerdict v) {
  switch (v) {
    case ErrorVerdict::within: return "within";
    case ErrorVerdict::beyond: return "beyond";
    case ErrorVerdict::not_resolved: return "not resolved";
  }
  return "?";
}

Knee find_knee(const std::vector<SweepPoint>& points, const std::map<double, Tolerance>& tolerance) {
  std::vector<double> values;
  for (const auto& p : points)
    if (std::none_of(values.begin(), values.end(), [&](double v) { return same_value(v, p.value); }))
      values.push_back(p.value);
  struct Candidate {
    std::string text;
    double cost = 0;
    std::string why_not;
  };
  std::vector<Candidate> candidates;
  for (double v : values) {
    Candidate c;
    for (const auto& p : points) {
      if (!same_value(p.value, v)) continue;
      c.text = p.value_text;
      const auto tol = tolerance.find(p.d3);
      if (!p.all_ok()) {
        c.why_not = fmt::format("{} of {} seeds failed at D3 = {}", p.n_cases - p.n_ok, p.n_cases, p.d3);
      } else if (tol == tolerance.end()) {
        c.why_not = fmt::format("no tolerance for D3 = {}", p.d3);
      } else {
        const auto& ep = p.error.at("peak_qp");
        const auto& er = p.error.at("post_peak_qp");
        const ErrorVerdict vp = error_verdict(ep, tol->second.peak), vr = error_verdict(er, tol->second.post_peak);
        if (ep.n == 0)
          c.why_not = fmt::format("D3 = {}: no seed to compare with the reference", p.d3);
        else if (vp != ErrorVerdict::within || vr != ErrorVerdict::within)
          c.why_not = fmt::format("D3 = {}: error {:+.4f} peak ({}), {:+.4f} post-peak ({}) against ±{:.4f}, ±{:.4f}",
                                  p.d3, ep.mean, verdict_name(vp), er.mean, verdict_name(vr), tol->second.peak,
                                  tol->second.post_peak);
      }
      if (!c.why_not.empty()) break;
      c.cost += p.cost_per_strain;
    }
    candidates.push_back(c);
  }
  Knee knee;
  const Candidate* best = nullptr;
  for (const auto& c : candidates)
    if (c.why_not.empty() && (!best || c.cost < best->cost)) best = &c;
  if (best) {
    knee.value_text = best->text;
    knee.cost = best->cost;
  }
  for (const auto& c : candidates)
    if (!c.why_not.empty()) knee.rejected.push_back(fmt::format("{}: {}", c.text, c.why_not));
  return knee;
}

DefaultDecision decide_default(const std::vector<SweepPoint>& points, const std::map<double, Tolerance>& tolerance,
                               const Knee& knee, double default_value) {
  double default_cost = 0;
  bool failed = false, beyond = false, unresolved = false;
  for (const auto& p : points) {
    if (!same_value(p.value, default_value)) continue;
    default_cost += p.cost_per_strain;
    if (!p.all_ok()) failed = true;
    const auto tol = tolerance.find(p.d3);
    if (tol == tolerance.end() || p.error.at("peak_qp").n == 0) continue;
    for (const auto v : {error_verdict(p.error.at("peak_qp"), tol->second.peak),
                         error_verdict(p.error.at("post_peak_qp"), tol->second.post_peak)}) {
      beyond = beyond || v == ErrorVerdict::beyond;
      unresolved = unresolved || v == ErrorVerdict::not_resolved;
    }
  }
  if (!knee.value_text) return {false, "no value qualifies as a knee"};
  const bool is_knee = same_value(std::stod(*knee.value_text), default_value);
  if (is_knee) return {false, "it is the knee"};
  if (failed) return {true, "seeds failed at the default"};
  if (beyond) return {true, "an error of the default lies beyond the tolerance"};
  if (knee.cost * kMinSpeedup <= default_cost) return {true, "the knee is cheaper and within the tolerance"};
  if (knee.cost < default_cost)
    return {false, fmt::format("the knee is cheaper by less than {:.1f}×, which the machine's speed drift "
                               "can give: no gain to claim", kMinSpeedup)};
  return {false, unresolved ? "its errors are not resolved from the realisation floor at this number of seeds "
                              "(neither within nor beyond the tolerance), and the knee costs more"
                            : "its errors are within the tolerance"};
}

}  // namespace fdem::sweep
