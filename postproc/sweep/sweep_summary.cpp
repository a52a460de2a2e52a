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

const char* cost_unit(CostMeasure measure) { return measure == CostMeasure::steps ? "steps" : "s"; }

std::vector<SweepPoint> summarize_sweep(const std::vector<SweepCase>& cases, double reference, double strain,
                                        bool paired, CostMeasure measure) {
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
      cost.push_back((measure == CostMeasure::steps ? static_cast<double>(c.steps) : c.wall_s) / strain);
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

ErrorVerdict error_verdict(const study::SampleStats& e, double margin) {
  if (e.n < 2 || std::isnan(e.half_width)) return ErrorVerdict::not_resolved;
  if (std::abs(e.mean) + e.half_width < margin) return ErrorVerdict::equivalent;
  if (std::abs(e.mean) - e.half_width > margin) return ErrorVerdict::beyond;
  return ErrorVerdict::not_resolved;
}

const char* verdict_name(ErrorVerdict v) {
  switch (v) {
    case ErrorVerdict::equivalent: return "equivalent";
    case ErrorVerdict::beyond: return "beyond";
    case ErrorVerdict::not_resolved: return "not resolved";
  }
  return "?";
}

std::optional<int> seeds_needed(const study::SampleStats& e, double margin) {
  if (e.n < 2 || std::isnan(e.sd) || std::abs(e.mean) >= margin) return std::nullopt;
  const double room = margin - std::abs(e.mean);
  for (int n = 2; n <= kMostSeedsCounted; ++n)
    if (study::student_t_quantile(0.975, n - 1) * e.sd / std::sqrt(static_cast<double>(n)) < room) return n;
  return kMostSeedsCounted + 1;
}

namespace {

// "peak +0.0060 ± 0.0025 (not resolved: 9 seeds would show it equivalent)"
std::string error_with_verdict(const char* name, const study::SampleStats& e, double margin) {
  const ErrorVerdict v = error_verdict(e, margin);
  std::string why = verdict_name(v);
  if (v == ErrorVerdict::not_resolved) {
    if (e.n < 2)
      why += ": one paired seed, no interval";
    else if (const auto n = seeds_needed(e, margin); n && *n > kMostSeedsCounted)
      why += fmt::format(": more than {} seeds would be needed to show it equivalent", kMostSeedsCounted);
    else if (n)
      why += fmt::format(": {} seeds would show it equivalent", *n);
    else
      why += ": its mean is outside the margin, no number of seeds shows it equivalent";
  }
  return fmt::format("{} {:+.4f} ± {:.4f} ({})", name, e.mean, e.half_width, why);
}

}  // namespace

Knee find_knee(const std::vector<SweepPoint>& points, const Margin& margin) {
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
      const auto& ep = p.error.at("peak_qp");
      const auto& er = p.error.at("post_peak_qp");
      if (!p.all_ok())
        c.why_not = fmt::format("{} of {} seeds failed at D3 = {}", p.n_cases - p.n_ok, p.n_cases, p.d3);
      else if (ep.n == 0)
        c.why_not = fmt::format("D3 = {}: no seed to compare with the reference", p.d3);
      else if (const MetricMargins m = margin.at(p.d3);
               error_verdict(ep, m.peak) != ErrorVerdict::equivalent ||
               error_verdict(er, m.post_peak) != ErrorVerdict::equivalent)
        c.why_not = fmt::format("D3 = {}: error {}, {} against ±{:.4f}, ±{:.4f}", p.d3,
                                error_with_verdict("peak", ep, m.peak),
                                error_with_verdict("post-peak", er, m.post_peak), m.peak, m.post_peak);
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

DefaultDecision decide_default(const std::vector<SweepPoint>& points, const Margin& margin, const Knee& knee,
                               double default_value) {
  double default_cost = 0;
  bool failed = false, beyond = false, unresolved = false;
  for (const auto& p : points) {
    if (!same_value(p.value, default_value)) continue;
    default_cost += p.cost_per_strain;
    if (!p.all_ok()) failed = true;
    if (p.error.at("peak_qp").n == 0) continue;
    const MetricMargins m = margin.at(p.d3);
    for (const auto v : {error_verdict(p.error.at("peak_qp"), m.peak),
                         error_verdict(p.error.at("post_peak_qp"), m.post_peak)}) {
      beyond = beyond || v == ErrorVerdict::beyond;
      unresolved = unresolved || v == ErrorVerdict::not_resolved;
    }
  }
  if (!knee.value_text) return {false, "no value qualifies as a knee"};
  const bool is_knee = same_value(std::stod(*knee.value_text), default_value);
  if (is_knee) return {false, "it is the knee"};
  if (failed) return {true, "seeds failed at the default"};
  if (beyond) return {true, "an error of the default lies beyond the margin"};
  if (knee.cost * kMinSpeedup <= default_cost) return {true, "the knee is cheaper and shown equivalent"};
  if (knee.cost < default_cost)
    return {false, fmt::format("the knee is cheaper by less than {:.1f}×, which the machine's speed drift "
                               "can give: no gain to claim", kMinSpeedup)};
  return {false, unresolved ? "its errors are not resolved against the margin at this number of seeds, and the "
                              "knee costs more"
                            : "it is shown equivalent and the knee costs more"};
}

}  // namespace fdem::sweep
