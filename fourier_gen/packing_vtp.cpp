#include "fourier_gen/packing_vtp.h"

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <stdexcept>

#include "postproc/paraview/vtp_file.h"

namespace fdem {


void write_contours_vtp(const std::string& path, const std::vector<Polygon>& contours,
                        const std::vector<double>& r0) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> id;
  id->SetName("id");
  vtkNew<vtkDoubleArray> rad;
  rad->SetName("r0");
  for (std::size_t i = 0; i < contours.size(); ++i) {
    polys->InsertNextCell(static_cast<vtkIdType>(contours[i].size()));
    for (const Vec2& v : contours[i]) polys->InsertCellPoint(pts->InsertNextPoint(v.x(), v.y(), 0.0));
    id->InsertNextValue(static_cast<int>(i));
    rad->InsertNextValue(r0.at(i));
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(id);
  pd->GetCellData()->AddArray(rad);
  write_polydata(path, pd, VtpEncoding::Binary);
}

void write_circles_vtp(const std::string& path, const std::vector<std::vector<Circle>>& circles) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIntArray> id;
  id->SetName("id");
  vtkNew<vtkDoubleArray> rad;
  rad->SetName("radius");
  for (std::size_t i = 0; i < circles.size(); ++i)
    for (const Circle& c : circles[i]) {
      const vtkIdType k = pts->InsertNextPoint(c.c.x(), c.c.y(), 0.0);
      verts->InsertNextCell(1, &k);
      id->InsertNextValue(static_cast<int>(i));
      rad->InsertNextValue(c.r);
    }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  pd->GetPointData()->AddArray(id);
  pd->GetPointData()->AddArray(rad);
  write_polydata(path, pd, VtpEncoding::Binary);
}

}  // namespace fdem
