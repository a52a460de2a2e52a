#include "fourier_gen/vtp_file.h"

#include <fmt/format.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <stdexcept>

namespace fdem {

void write_polydata(const std::string& path, vtkPolyData* pd, VtpEncoding encoding) {
  const std::string tmp = fmt::format("{}.tmp{}.vtp", path, static_cast<long>(getpid()));
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(tmp.c_str());
  w->SetInputData(pd);
  if (encoding == VtpEncoding::Ascii)
    w->SetDataModeToAscii();
  else
    w->SetDataModeToBinary();
  if (w->Write() != 1 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: cannot write VTK PolyData file", path));
  }
}

}  // namespace fdem
