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

std::map<double, Tolerance> tolerance_from_size_sweep(const std::vector<SweepCase>& n_grains_cases, int n_grains) {
  std::map<double, std::vector<double>> peak, post;
  for (const auto& c : n_grains_cases)
    if (c.ok() && c.n_grains == n_grains) {
      peak[c.d3].push_back(c.metric.at("peak_qp"));
      post[c.d3].push_back(c.metric.at("post_peak_qp"));
    }
  std::map<double, Tolerance> out;
  for (const auto& [d3, v] : peak) {
    const auto sp = study::sample_stats(v), sr = study::sample_stats(post[d3]);
    if (sp.n < 2) continue;
    out[d3] = {0.5 * sp.sd, 0.5 * sr.sd,
               fmt::format("half the sd of {} seeds of {} grains (n_grains sweep)", sp.n, n_grains)};
  }
  return out;
}

Tolerance tolerance_from_reference(const SweepPoint& reference, int n, int n_study) {
  const double scale = std::sqrt(static_cast<double>(n) / n_study);
  return {0.5 * scale * reference.stats.at("peak_qp").sd, 0.5 * scale * reference.stats.at("post_peak_qp").sd,
          fmt::format("half the reference's sd over {} seeds of {} grains, scaled by sqrt({}/{})",
                      reference.stats.at("peak_qp").n, n, n, n_study)};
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
        const double ep = p.error.at("peak_qp").mean, er = p.error.at("post_peak_qp").mean;
        if (p.error.at("peak_qp").n == 0 || !(std::abs(ep) < tol->second.peak) || !(std::abs(er) < tol->second.post_peak))
          c.why_not = fmt::format("D3 = {}: error {:+.4f} peak, {:+.4f} post-peak against ±{:.4f}, ±{:.4f}", p.d3,
                                  ep, er, tol->second.peak, tol->second.post_peak);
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

}  // namespace fdem::sweep
