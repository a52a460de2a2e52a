#include "core/packing_restate.h"

#include "core/overlap_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdem {

namespace {

// The dump and where its records are, for messages.
struct DumpSource {
  const GrainDump& dump;
  const std::string& path;
  const std::vector<std::size_t>& lines;
};

[[noreturn]] void fail(const DumpSource& s, std::size_t k, const std::string& what) {
  throw std::runtime_error(fmt::format("{}:{}: {}", s.path, s.lines.at(k), what));
}

// The record of each grain of the packing in the dump (its index in dump.grains), after
// refusing bodies that are no grain, repeated bodies, and missing ones.
std::vector<std::size_t> record_of_each_grain(const DumpSource& s, std::size_t n) {
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> record(n, kNone);
  for (std::size_t k = 0; k < s.dump.grains.size(); ++k) {
    const std::int64_t body = s.dump.grains[k].id;
    if (body < 1 || body > static_cast<std::int64_t>(n))
      fail(s, k, fmt::format("dump body {} is no grain of the packing (bodies 1..{})", body, n));
    std::size_t& r = record[static_cast<std::size_t>(body - 1)];
    if (r != kNone) fail(s, k, fmt::format("dump body {} appears twice (first on line {})", body, s.lines.at(r)));
    r = k;
  }
  const auto missing = std::find(record.begin(), record.end(), kNone);
  if (missing != record.end())
    throw std::runtime_error(fmt::format("{}: the dump has {} bodies, the packing {} grains: body {} (grain {}) is "
                                         "missing", s.path, s.dump.grains.size(), n, missing - record.begin() + 1,
                                         missing - record.begin()));
  return record;
}

// Refuses circles of two grains overlapping deeper than kMaxRestatedOverlap (the
// overlap test of `fourier_gen check`, core/overlap_check.h circle_overlaps).
void require_contact_overlaps_only(const Packing& p, const DumpSource& s, const std::vector<std::size_t>& record) {
  std::vector<std::vector<Vec2>> centres(p.grains.size());
  std::vector<std::vector<double>> radii(p.grains.size());
  double r_max = 0, r0_min = INFINITY;
  for (std::size_t i = 0; i < p.grains.size(); ++i) {
    r0_min = std::min(r0_min, p.grains[i].r0);
    for (const PackingCircle& c : p.circles[i]) {
      centres[i].emplace_back(c.x, c.y);
      radii[i].push_back(c.r);
      r_max = std::max(r_max, c.r);
    }
  }
  if (4 * r_max >= std::min(p.Lx, p.Ly))
    throw std::runtime_error(fmt::format("{}: the cell {} x {} is smaller than 4 times the largest circle radius {}: "
                                         "the overlaps of the grains cannot be tested", s.path, p.Lx, p.Ly, r_max));
  const CircleOverlaps o = circle_overlaps(centres, radii, p.Lx, p.Ly);
  const double limit = kMaxRestatedOverlap * r0_min;
  if (o.max_depth <= limit) return;
  const std::size_t a = record[static_cast<std::size_t>(o.deepest_a)], b = record[static_cast<std::size_t>(o.deepest_b)];
  fail(s, std::max(a, b),
       fmt::format("dump bodies {} and {} (lines {} and {}) overlap by {} m = {:.3g} r0 of the smallest grain: deeper "
                   "than grains in contact (at most {} r0, {} m); not a state of a run of this packing",
                   o.deepest_a + 1, o.deepest_b + 1, s.lines.at(a), s.lines.at(b), o.max_depth, o.max_depth / r0_min,
                   kMaxRestatedOverlap, limit));
}

}  // namespace

Packing restate_packing(const Packing& original, const GrainDump& dump, const std::string& dump_path,
                        const std::vector<std::size_t>& dump_lines) {
  const DumpSource state{dump, dump_path, dump_lines};
  const std::vector<std::size_t> record = record_of_each_grain(state, original.grains.size());
  Packing p = original;
  p.Lx = state.dump.cell.lx;
  p.Ly = state.dump.cell.ly;
  for (std::size_t i = 0; i < p.grains.size(); ++i) {
    const GrainRecord& r = state.dump.grains[record[i]];
    if (!(r.x >= 0 && r.x < p.Lx && r.y >= 0 && r.y < p.Ly))
      fail(state, record[i],
           fmt::format("dump body {} at ({}, {}) is outside the cell {} x {}", r.id, r.x, r.y, p.Lx, p.Ly));
    PackingGrain& g = p.grains[i];
    const double turn = r.angle - g.theta, c = std::cos(turn), s = std::sin(turn);
    const auto move = [&](double& x, double& y) {
      const double dx = x - g.x, dy = y - g.y;
      x = r.x + c * dx - s * dy;
      y = r.y + s * dx + c * dy;
    };
    for (PackingCircle& k : p.circles[i]) move(k.x, k.y);
    if (i < p.contours.size())
      for (Vec2& v : p.contours[i]) move(v.x(), v.y());
    g.x = r.x;
    g.y = r.y;
    g.theta = r.angle;
  }
  require_contact_overlaps_only(p, state, record);
  return p;
}

}  // namespace fdem
