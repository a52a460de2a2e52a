#include "fourier_gen/image_contours.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkContourFilter.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNMReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStripper.h>

namespace fdem {

namespace {

vtkSmartPointer<vtkImageReader2> reader_for(const std::string& path) {
  std::string ext = path.substr(path.find_last_of('.') + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  vtkSmartPointer<vtkImageReader2> r;
  if (ext == "png") r = vtkSmartPointer<vtkPNGReader>::New();
  else if (ext == "pgm" || ext == "pnm" || ext == "ppm") r = vtkSmartPointer<vtkPNMReader>::New();
  else throw std::runtime_error(fmt::format("{}: unknown image type '.{}' (use .png or .pgm)", path, ext));
  if (!r->CanReadFile(path.c_str())) throw std::runtime_error(fmt::format("{}: not a readable {} image", path, ext));
  r->SetFileName(path.c_str());
  return r;
}

bool point_in_polygon(const Vec2& x, const Polygon& poly) {
  bool inside = false;
  for (std::size_t j = 0, k = poly.size() - 1; j < poly.size(); k = j++)
    if ((poly[j].y() > x.y()) != (poly[k].y() > x.y()) &&
        x.x() < poly[k].x() + (x.y() - poly[k].y()) * (poly[j].x() - poly[k].x()) / (poly[j].y() - poly[k].y()))
      inside = !inside;
  return inside;
}

}  // namespace

std::vector<Polygon> image_grain_contours(const std::string& path, const ImageContourOptions& opt) {
  auto reader = reader_for(path);
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  vtkDataArray* px = img->GetPointData()->GetScalars();
  if (!px || px->GetNumberOfTuples() == 0) throw std::runtime_error(fmt::format("{}: image has no pixels", path));
  // Grey level = mean of the colour components (alpha excluded), so RGB(A) works too.
  const int nc = px->GetNumberOfComponents(), ncol = nc == 2 || nc == 4 ? nc - 1 : nc;
  vtkNew<vtkImageData> grey;
  grey->SetDimensions(img->GetDimensions());
  grey->AllocateScalars(VTK_DOUBLE, 1);
  double lo = INFINITY, hi = -INFINITY;
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i) {
    double g = 0.0;
    for (int c = 0; c < ncol; ++c) g += px->GetComponent(i, c);
    g /= ncol;
    grey->GetPointData()->GetScalars()->SetComponent(i, 0, g);
    lo = std::min(lo, g), hi = std::max(hi, g);
  }
  if (!(hi > lo)) throw std::runtime_error(fmt::format("{}: image is uniform (grey level {}), no grains", path, lo));

  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(grey);
  contour->SetValue(0, lo + opt.threshold * (hi - lo));
  vtkNew<vtkStripper> stripper;  // joins the marching-squares segments into polylines
  stripper->SetInputConnection(contour->GetOutputPort());
  stripper->JoinContiguousSegmentsOn();
  stripper->Update();
  vtkPolyData* lines = stripper->GetOutput();

  std::vector<Polygon> loops;
  vtkCellArray* cells = lines->GetLines();
  vtkNew<vtkIdList> ids;
  for (cells->InitTraversal(); cells->GetNextCell(ids);) {
    const vtkIdType n = ids->GetNumberOfIds();
    if (n < 4 || ids->GetId(0) != ids->GetId(n - 1)) continue;  // open: cut by the border
    Polygon p;
    for (vtkIdType k = 0; k + 1 < n; ++k) {
      double x[3];
      lines->GetPoint(ids->GetId(k), x);
      p.emplace_back(x[0] * opt.pixel_size, x[1] * opt.pixel_size);
    }
    const double a = polygon_properties(p).area;
    if (std::abs(a) < opt.min_pixels * opt.pixel_size * opt.pixel_size) continue;
    if (a < 0.0) std::reverse(p.begin(), p.end());
    loops.push_back(std::move(p));
  }
  // The iso-lines are the same whichever side is the grain, so bright and dark grains
  // need no option; a loop inside another loop is a hole of that grain and is skipped.
  std::vector<Polygon> grains;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    bool nested = false;
    for (std::size_t j = 0; j < loops.size() && !nested; ++j)
      nested = j != i && point_in_polygon(loops[i].front(), loops[j]);
    if (!nested) grains.push_back(loops[i]);
  }
  return grains;
}

}  // namespace fdem
