#include "fourier_gen/packing_preview.h"

#include "core/atomic_file.h"

#include <fmt/format.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace fdem {

namespace {

using Rgb = std::array<unsigned char, 3>;

struct Canvas {
  int w, h;
  double px;  // pixels per metre
  std::vector<unsigned char> rgb;
  void set(int x, int y, const Rgb& c) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    std::copy(c.begin(), c.end(), rgb.begin() + 3 * (static_cast<std::size_t>(y) * w + x));
  }
};

// Even-odd scanline fill at pixel centres; the polygon is shifted by t (metres).
void fill_polygon(Canvas& cv, const Polygon& poly, const Vec2& t, const Rgb& c) {
  double y0 = INFINITY, y1 = -INFINITY;
  for (const Vec2& v : poly) { y0 = std::min(y0, v.y() + t.y()); y1 = std::max(y1, v.y() + t.y()); }
  const int j0 = std::max(0, static_cast<int>(std::floor(y0 * cv.px))), j1 = std::min(cv.h - 1, static_cast<int>(std::ceil(y1 * cv.px)));
  std::vector<double> xs;
  for (int j = j0; j <= j1; ++j) {
    const double y = (j + 0.5) / cv.px;
    xs.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 a = poly[i] + t, b = poly[(i + 1) % poly.size()] + t;
      if ((a.y() <= y) != (b.y() <= y)) xs.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2)
      for (int i = static_cast<int>(std::ceil(xs[k] * cv.px - 0.5)); i + 0.5 <= xs[k + 1] * cv.px; ++i) cv.set(i, j, c);
  }
}

void outline_circle(Canvas& cv, const Circle& cir, const Vec2& t, const Rgb& c) {
  const int steps = std::max(16, static_cast<int>(2 * M_PI * cir.r * cv.px));
  for (int k = 0; k < steps; ++k) {
    const double a = 2 * M_PI * k / steps;
    const Vec2 p = cir.c + t + cir.r * Vec2(std::cos(a), std::sin(a));
    cv.set(static_cast<int>(std::floor(p.x() * cv.px)), static_cast<int>(std::floor(p.y() * cv.px)), c);
  }
}

}  // namespace

void write_packing_preview(const std::string& path, const std::vector<Polygon>& contours,
                           const std::vector<std::vector<Circle>>& world_circles, double Lx,
                           double Ly, int width_px) {
  Canvas cv{width_px, std::max(1, static_cast<int>(std::lround(width_px * Ly / Lx))), width_px / Lx, {}};
  cv.rgb.assign(static_cast<std::size_t>(cv.w) * cv.h * 3, 255);
  for (std::size_t i = 0; i < contours.size(); ++i) {
    // Tan shades varying with the id so that neighbouring grains are told apart.
    const unsigned char shade = static_cast<unsigned char>(150 + (i * 37) % 70);
    const Rgb fill{shade, static_cast<unsigned char>(shade * 0.85), static_cast<unsigned char>(shade * 0.6)};
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const Vec2& v : contours[i]) {
      x0 = std::min(x0, v.x()); y0 = std::min(y0, v.y()); x1 = std::max(x1, v.x()); y1 = std::max(y1, v.y());
    }
    // Circles only where they can be told apart (grain at least ~30 px across).
    const bool circles = i < world_circles.size() && (x1 - x0) * cv.px >= 30;
    for (int kx = -1; kx <= 1; ++kx)
      for (int ky = -1; ky <= 1; ++ky) {
        const Vec2 t(kx * Lx, ky * Ly);
        if (x1 + t.x() < 0 || x0 + t.x() > Lx || y1 + t.y() < 0 || y0 + t.y() > Ly) continue;  // image off the box
        fill_polygon(cv, contours[i], t, fill);
        if (circles)
          for (const Circle& c : world_circles[i]) outline_circle(cv, c, t, {90, 60, 40});
      }
  }
  vtkNew<vtkImageData> img;
  img->SetDimensions(cv.w, cv.h, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  // VTK images start at the bottom row, as our y axis does.
  std::copy(cv.rgb.begin(), cv.rgb.end(), static_cast<unsigned char*>(img->GetScalarPointer()));
  write_file_atomically_via(
      path,
      [&](const std::string& tmp) {
        vtkNew<vtkPNGWriter> w;
        w->SetFileName(tmp.c_str());
        w->SetInputData(img);
        w->Write();
        if (w->GetErrorCode() != 0) throw std::runtime_error(fmt::format("{}: cannot write PNG", path));
      },
      ".png");
}

}  // namespace fdem
