#include "fourier_gen/seed_process.h"

#include "core/periodic.h"
#include "fourier_gen/interrupt.h"
#include "fourier_gen/periodic_voronoi.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace fdem {

std::vector<Vec2> hard_core_points(int n, double L, double min_dist, std::mt19937_64& rng) {
  const double fraction = n * M_PI * min_dist * min_dist / 4.0 / (L * L);
  if (n < 1 || !(L > 0) || !(min_dist >= 0) || fraction > 0.5)
    throw std::invalid_argument(fmt::format(
        "hard_core_points: cannot place n = {} points {} apart in a {}x{} box (disc fraction {:.3f} > 0.5)", n,
        min_dist, L, L, fraction));
  // Background grid with cells >= min_dist: only the 3x3 neighbouring bins can conflict.
  const int nb = std::max(1, static_cast<int>(std::floor(L / std::max(min_dist, 1e-300))));
  const int bins = std::min(nb, 4096);
  const double bw = L / bins;
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(bins) * bins);
  std::uniform_real_distribution<double> u(0.0, L);
  std::vector<Vec2> pts;
  pts.reserve(n);
  const long max_tries = 2000L * n;
  for (long tries = 0; static_cast<int>(pts.size()) < n; ++tries) {
    if (tries > max_tries)
      throw std::invalid_argument(fmt::format("hard_core_points: placed only {} of {} points after {} tries",
                                              pts.size(), n, max_tries));
    const Vec2 p(u(rng), u(rng));
    const int bx = std::min(bins - 1, static_cast<int>(p.x() / bw));
    const int by = std::min(bins - 1, static_cast<int>(p.y() / bw));
    bool ok = true;
    for (int dx = -1; dx <= 1 && ok; ++dx)
      for (int dy = -1; dy <= 1 && ok; ++dy) {
        const int gx = (bx + dx + bins) % bins, gy = (by + dy + bins) % bins;
        for (int j : grid[gx * bins + gy]) {
          const Vec2 d(minimum_image(pts[j].x() - p.x(), L), minimum_image(pts[j].y() - p.y(), L));
          if (d.squaredNorm() < min_dist * min_dist) { ok = false; break; }
        }
      }
    if (!ok) continue;
    grid[bx * bins + by].push_back(static_cast<int>(pts.size()));
    pts.push_back(p);
  }
  return pts;
}

void lloyd_relax(std::vector<Vec2>& seeds, double L, int iterations) {
  for (int it = 0; it < iterations; ++it) {
    throw_if_interrupted();
    const auto cells = periodic_voronoi(seeds, L);
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const Vec2 c = polygon_properties(cells[i].polygon).centroid;
      seeds[i] = {wrap_periodic(c.x(), L), wrap_periodic(c.y(), L)};
    }
  }
}

}  // namespace fdem
