#include "postproc/paraview/vtp_file.h"

#include "core/atomic_file.h"

#include <fmt/format.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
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

}  // namespace fdem
