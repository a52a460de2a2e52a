#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <fmt/format.h>
#include <unistd.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include "fourier_gen/figure_grains.h"
#include "postproc/paraview/vtp_file.h"

namespace fdem {

namespace {

// A closed polyline through `pts` (the first point id is repeated at the end).
void add_loop(vtkPoints* points, vtkCellArray* lines, const std::vector<Vec2>& pts) {
  const vtkIdType first = points->GetNumberOfPoints();
  lines->InsertNextCell(static_cast<vtkIdType>(pts.size() + 1));
  for (const Vec2& p : pts) lines->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), 0.0));
  lines->InsertCellPoint(first);
}

}  // namespace

void write_grains_vtp(const std::string& contours_path, const std::string& circles_path,
                      const std::vector<FigureGrain>& grains, double spacing) {
  vtkNew<vtkPoints> cp, sp;
  vtkNew<vtkCellArray> cl, sl;
  vtkNew<vtkIntArray> cg, sg;
  vtkNew<vtkDoubleArray> sr;
  cg->SetName("grain");
  sg->SetName("grain");
  sr->SetName("radius");
  constexpr int kSides = 72;
  for (std::size_t k = 0; k < grains.size(); ++k) {
    const Vec2 shift(spacing * static_cast<double>(k), 0.0);
    std::vector<Vec2> pts;
    for (const Vec2& v : grains[k].contour) pts.push_back(v + shift);
    add_loop(cp, cl, pts);
    cg->InsertNextValue(static_cast<int>(k));
    for (const Circle& c : grains[k].circles) {
      pts.clear();
      for (int s = 0; s < kSides; ++s) {
        const double t = 2.0 * M_PI * s / kSides;
        pts.push_back(c.c + shift + c.r * Vec2(std::cos(t), std::sin(t)));
      }
      add_loop(sp, sl, pts);
      sg->InsertNextValue(static_cast<int>(k));
      sr->InsertNextValue(c.r);
    }
  }
  vtkNew<vtkPolyData> contours, circles;
  contours->SetPoints(cp);
  contours->SetLines(cl);
  contours->GetCellData()->AddArray(cg);
  circles->SetPoints(sp);
  circles->SetLines(sl);
  circles->GetCellData()->AddArray(sg);
  circles->GetCellData()->AddArray(sr);
  write_polydata(contours_path, contours, VtpEncoding::Ascii);  // readable, byte-reproducible
  write_polydata(circles_path, circles, VtpEncoding::Ascii);
}

}  // namespace fdem
