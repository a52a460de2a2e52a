#pragma once
// Grain outlines from a binary image (PNG or PGM), read and contoured with VTK.
#include <string>
#include <vector>

#include "core/polygon.h"

namespace fdem {

struct ImageContourOptions {
  double threshold = 0.5;   // iso-level as a fraction of the image's grey range
  double min_pixels = 50;   // outlines enclosing fewer pixels are noise and dropped
  double pixel_size = 1.0;  // length of one pixel in output units
};

// One counter-clockwise polygon per grain (bright or dark grains alike), in image coordinates (origin at the
// bottom-left pixel centre, x right, y up) × pixel_size. Outlines cut by the image border
// (open iso-lines) and holes inside grains are skipped. Throws std::runtime_error naming
// the file if it cannot be read, has an unknown extension, or is uniform. The file is
// validated before VTK reads it (binary PGM/PPM: header fields and data size; PNG:
// signature, IHDR, every chunk whole with its CRC, IEND), since VTK's readers hang or
// crash on truncated files; more than limits::kMaxImagePixels pixels are refused.
std::vector<Polygon> image_grain_contours(const std::string& path, const ImageContourOptions& opt = {});

}  // namespace fdem
