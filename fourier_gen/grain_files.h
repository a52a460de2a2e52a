#pragma once
// The per-grain CSV files of docs/formats.md: contour (x,y) and circles (x,y,r).
#include <string>
#include <vector>

#include "core/circle.h"
#include "core/polygon.h"

namespace fdem {

// Contour CSV with columns x,y (other columns ignored). A last row that repeats the
// first (an explicitly closed contour) is dropped. Throws std::runtime_error naming the
// file (and line and value where there is one) for fewer than 3 points, a coordinate
// beyond limits::kMaxLength, a contour smaller than limits::kMinLength, a vertex that
// repeats the previous one, or a polygon that is not simple; a clockwise contour is
// reversed so the result is counter-clockwise. `lines`, if given, receives the file line
// of each vertex of the result (so that later errors can name them).
Polygon read_contour_csv(const std::string& path, std::vector<int>* lines = nullptr);
void write_contour_csv(const std::string& path, const Polygon& contour);

// Circles CSV with columns x,y,r; r must be > 0.
std::vector<Circle> read_circles_csv(const std::string& path);
void write_circles_csv(const std::string& path, const std::vector<Circle>& circles);

}  // namespace fdem
