#pragma once
// Writing a VTK PolyData (.vtp) file with VTK's own vtkXMLPolyDataWriter, atomically: to
// a temporary file, renamed at the end (core/atomic_file.h). Every .vtp of the project
// goes through here: fourier_gen's figures and packing previews, and the ParaView series
// of a run (paraview_series.h: fix fdem/vtk, the study's series).
#include <string>

class vtkPolyData;

namespace fdem {

enum class VtpEncoding { Ascii, Binary };

// Throws std::runtime_error naming `path` if the file cannot be written.
void write_polydata(const std::string& path, vtkPolyData* pd, VtpEncoding encoding);

}  // namespace fdem
