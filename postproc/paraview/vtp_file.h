#pragma once
// Writing a VTK PolyData (.vtp) file with VTK's own vtkXMLPolyDataWriter, atomically: to
// a temporary file, renamed at the end (core/atomic_file.h); and reading one back with
// vtkXMLPolyDataReader. Every .vtp of the project
// goes through here: fourier_gen's figures and packing previews, and the ParaView series
// of a run (paraview_series.h: fix fdem/vtk, the study's series).
#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace fdem {

enum class VtpEncoding { Ascii, Binary };

// Throws std::runtime_error naming `path` if the file cannot be written.
void write_polydata(const std::string& path, vtkPolyData* pd, VtpEncoding encoding);

// The PolyData of a .vtp file. Throws std::runtime_error naming `path` if VTK's reader
// reports an error (a missing, cut or malformed file).
vtkSmartPointer<vtkPolyData> read_polydata(const std::string& path);

}  // namespace fdem
