#include "fourier_gen/grain_files.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/csv_table.h"
#include "fourier_gen/csv_io.h"
#include "fourier_gen/limits.h"

namespace fdem {

namespace {

// The contour's signed area; polygon_properties refuses a zero one without naming the file.
double signed_area(const Polygon& p, const std::string& path) {
  try {
    return polygon_properties(p).area;
  } catch (const std::invalid_argument&) {
    throw std::runtime_error(
        fmt::format("{}: the contour has zero area (its {} points lie on one line)", path, p.size()));
  }
}

}  // namespace

Polygon read_contour_csv(const std::string& path, std::vector<int>* lines) {
  const CsvTable t = read_csv_table(path, {}, {"x", "y"});
  const std::size_t ix = t.column("x"), iy = t.column("y");
  Polygon p;
  double extent = 0.0;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const Vec2 v(t.rows[k][ix], t.rows[k][iy]);
    for (int c = 0; c < 2; ++c)
      if (std::abs(v[c]) > limits::kMaxLength)
        throw std::runtime_error(fmt::format("{}:{}: {} = {} is beyond the physical range |{}| <= {:g} (m)", path,
                                             t.lines[k], c == 0 ? "x" : "y", v[c], c == 0 ? "x" : "y",
                                             limits::kMaxLength));
    if (!p.empty()) extent = std::max(extent, (v - p.front()).cwiseAbs().maxCoeff());
    p.push_back(v);
  }
  // An explicitly closed contour repeats its first vertex at the end: the closing edge
  // is implicit here, so the duplicate would be a zero-length edge (ODEC then puts a
  // circle of radius 2 r0 on the boundary).
  if (p.size() > 3 && (p.back() - p.front()).cwiseAbs().maxCoeff() <= 1e-12 * extent) p.pop_back();
  if (p.size() >= 3 && extent < limits::kMinLength)
    throw std::runtime_error(fmt::format("{}: the contour spans only {} (m), below the smallest size {:g}", path,
                                         extent, limits::kMinLength));
  for (std::size_t k = 1; k < p.size(); ++k)
    if (p[k] == p[k - 1])
      throw std::runtime_error(fmt::format("{}:{}: vertex ({}, {}) repeats the one on line {} (zero-length edge)", path,
                                           t.lines[k], p[k].x(), p[k].y(), t.lines[k - 1]));
  if (p.size() >= 3 && p.back() == p.front())
    throw std::runtime_error(fmt::format("{}:{}: vertex ({}, {}) repeats the first one (line {})", path,
                                         t.lines[p.size() - 1], p.back().x(), p.back().y(), t.lines[0]));
  if (p.size() < 3) throw std::runtime_error(fmt::format("{}: a contour needs >= 3 points, got {}", path, p.size()));
  if (!polygon_is_simple(p)) throw std::runtime_error(fmt::format("{}: the contour self-intersects", path));
  const bool clockwise = signed_area(p, path) < 0.0;
  if (clockwise) std::reverse(p.begin(), p.end());
  if (lines) {
    lines->assign(t.lines.begin(), t.lines.begin() + static_cast<std::ptrdiff_t>(p.size()));
    if (clockwise) std::reverse(lines->begin(), lines->end());
  }
  return p;
}

void write_contour_csv(const std::string& path, const Polygon& contour) {
  std::vector<std::vector<double>> rows;
  rows.reserve(contour.size());
  for (const Vec2& v : contour) rows.push_back({v.x(), v.y()});
  write_csv(path, {"x", "y"}, rows);
}

std::vector<Circle> read_circles_csv(const std::string& path) {
  const CsvTable t = read_csv_table(path, {}, {"x", "y", "r"});
  const std::size_t ix = t.column("x"), iy = t.column("y"), ir = t.column("r");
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
