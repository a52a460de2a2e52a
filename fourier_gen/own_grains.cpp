#include "fourier_gen/own_grains.h"

#include <stdexcept>

#include <fmt/format.h>

#include "fourier_gen/grain_files.h"

namespace fdem {

OwnGrain read_own_grain_csv(const std::string& path) {
  OwnGrain g;
  g.contour = read_contour_csv(path, &g.lines);
  g.name = path;
  return g;
}

OwnImageGrains read_own_grains_image(const std::string& path, const ImageContourOptions& opt) {
  TracedGrains traced = image_grain_contours(path, opt);
  OwnImageGrains out;
  out.cut_by_border = traced.cut_by_border;
  for (Polygon& p : traced.grains) {
    const Vec2 c = polygon_properties(p).centroid;
    out.grains.push_back(
        {std::move(p), fmt::format("{}: grain {} (centroid ({:.6g}, {:.6g}))", path, out.grains.size(), c.x(), c.y()), {}});
  }
  if (out.grains.empty())
    throw std::runtime_error(fmt::format("{}: no closed grain outlines found{}", path,
                                         traced.cut_by_border == 0
                                             ? std::string()
                                             : fmt::format(" ({} grain{} touching the image border dropped)",
                                                           traced.cut_by_border, traced.cut_by_border == 1 ? "" : "s")));
  return out;
}

ContourAnalysis analyze_own_grain(const OwnGrain& g, int n_angles, int n_max, const std::string& advice) {
  try {
    return analyze_contour(g.contour, n_angles, n_max);
  } catch (const NotStarShaped& e) {
    const auto name = [&](std::size_t k) {
      const Vec2& v = g.contour[k];
      return g.lines.empty() ? fmt::format("({:.6g}, {:.6g})", v.x(), v.y())
                             : fmt::format("line {} ({:.6g}, {:.6g})", g.lines[k], v.x(), v.y());
    };
    throw std::runtime_error(fmt::format("{}: {}{}", g.name, not_star_shaped_message(g.contour, e.edges, name),
                                         advice.empty() ? "" : "; " + advice));
  }
}

}  // namespace fdem
