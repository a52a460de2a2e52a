#include "fourier_gen/grain_files.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "fourier_gen/csv_io.h"

namespace fdem {

Polygon read_contour_csv(const std::string& path) {
  const CsvTable t = read_csv(path, {"x", "y"});
  const std::size_t ix = t.column("x", path), iy = t.column("y", path);
  Polygon p;
  for (const auto& r : t.rows) p.emplace_back(r[ix], r[iy]);
  if (p.size() < 3) throw std::runtime_error(fmt::format("{}: a contour needs >= 3 points, got {}", path, p.size()));
  if (!polygon_is_simple(p)) throw std::runtime_error(fmt::format("{}: the contour self-intersects", path));
  const double area = polygon_properties(p).area;
  if (area == 0.0) throw std::runtime_error(fmt::format("{}: the contour has zero area", path));
  if (area < 0.0) std::reverse(p.begin(), p.end());
  return p;
}

void write_contour_csv(const std::string& path, const Polygon& contour) {
  std::vector<std::vector<double>> rows;
  rows.reserve(contour.size());
  for (const Vec2& v : contour) rows.push_back({v.x(), v.y()});
  write_csv(path, {"x", "y"}, rows);
}

std::vector<Circle> read_circles_csv(const std::string& path) {
  const CsvTable t = read_csv(path, {"x", "y", "r"});
  const std::size_t ix = t.column("x", path), iy = t.column("y", path), ir = t.column("r", path);
  std::vector<Circle> cs;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const auto& r = t.rows[k];
    if (!(r[ir] > 0.0)) throw std::runtime_error(fmt::format("{}: data row {}: r = {} must be > 0", path, k + 1, r[ir]));
    cs.push_back({Vec2(r[ix], r[iy]), r[ir]});
  }
  if (cs.empty()) throw std::runtime_error(fmt::format("{}: no circles", path));
  return cs;
}

void write_circles_csv(const std::string& path, const std::vector<Circle>& circles) {
  std::vector<std::vector<double>> rows;
  rows.reserve(circles.size());
  for (const Circle& c : circles) rows.push_back({c.c.x(), c.c.y(), c.r});
  write_csv(path, {"x", "y", "r"}, rows);
}

}  // namespace fdem
