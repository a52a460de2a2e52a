#include "core/packing_restate.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace fdem {

Packing restate_packing(const Packing& original, const GrainDump& state) {
  const std::size_t n = original.grains.size();
  if (state.grains.size() != n)
    throw std::runtime_error(fmt::format("the dump has {} bodies, the packing {} grains", state.grains.size(), n));
  Packing p = original;
  p.Lx = state.cell.lx;
  p.Ly = state.cell.ly;
  std::vector<bool> seen(n, false);
  for (const GrainRecord& r : state.grains) {
    const std::int64_t id = r.id - 1;
    if (id < 0 || id >= static_cast<std::int64_t>(n) || seen[static_cast<std::size_t>(id)])
      throw std::runtime_error(fmt::format("dump body {} is no grain of the packing, or appears twice", r.id));
    if (!(r.x >= 0 && r.x < p.Lx && r.y >= 0 && r.y < p.Ly))
      throw std::runtime_error(fmt::format("dump body {} at ({}, {}) is outside the cell {} x {}", r.id, r.x, r.y,
                                           p.Lx, p.Ly));
    const auto i = static_cast<std::size_t>(id);
    seen[i] = true;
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
  return p;
}

}  // namespace fdem
