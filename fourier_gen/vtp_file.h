#pragma once
// Writing a VTK PolyData (.vtp) file atomically: to a temporary file, renamed at the end.
#include <string>

class vtkPolyData;

namespace fdem {

enum class VtpEncoding { Ascii, Binary };

// Throws std::runtime_error naming `path` if the file cannot be written.
void write_polydata(const std::string& path, vtkPolyData* pd, VtpEncoding encoding);

}  // namespace fdem
