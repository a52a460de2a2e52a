#include "postproc/paraview/vtp_file.h"

#include "core/atomic_file.h"
#include "postproc/paraview/vtk_error.h"

#include <fmt/format.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <stdexcept>

namespace fdem {

void write_polydata(const std::string& path, vtkPolyData* pd, VtpEncoding encoding) {
  write_file_atomically_via(
      path,
      [&](const std::string& tmp) {
        vtkNew<vtkXMLPolyDataWriter> w;
        w->SetFileName(tmp.c_str());
        w->SetInputData(pd);
        if (encoding == VtpEncoding::Ascii)
          w->SetDataModeToAscii();
        else
          w->SetDataModeToBinary();
        if (w->Write() != 1) throw std::runtime_error(fmt::format("{}: cannot write VTK PolyData file", path));
      },
      ".vtp");
}

vtkSmartPointer<vtkPolyData> read_polydata(const std::string& path) {
  vtkNew<vtkXMLPolyDataReader> r;
  vtkNew<KeepVtkError> error;
  r->AddObserver(vtkCommand::ErrorEvent, error);
  r->SetFileName(path.c_str());
  r->Update();
  if (!error->message.empty() || r->GetErrorCode() != 0)
    throw std::runtime_error(fmt::format("{}: not a readable PolyData file: {}", path,
                                         error->message.empty() ? "VTK's reader failed" : error->message));
  return r->GetOutput();
}

}  // namespace fdem
