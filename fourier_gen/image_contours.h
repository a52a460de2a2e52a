#pragma once
// Grain outlines from a binary image (PNG or PGM), read and contoured with VTK.
#include <cstdint>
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
// bottom-left pixel centre, x right, y up) × pixel_size. Holes inside grains are skipped.
// A grain that touches the image border is not whole, so it is dropped and counted: its
// iso-line is open, and it counts when the region between the line and the chord
// joining its ends holds at least min_pixels (less is noise along the border). Throws std::runtime_error naming
// the file if it cannot be read, has an unknown extension, or is uniform. The file is
// validated before VTK reads it (binary PGM/PPM: header fields and data size; PNG:
// signature, IHDR, every chunk whole with its CRC, IEND), since VTK's readers hang or
// crash on truncated files; an ASCII PGM (P2) is read by read_ascii_pgm, VTK having no
// reader for it; more than limits::kMaxImagePixels pixels are refused.
struct TracedGrains {
  std::vector<Polygon> grains;
  int cut_by_border = 0;  // grains dropped for touching the image border
};
TracedGrains image_grain_contours(const std::string& path, const ImageContourOptions& opt = {});

// The grey values of a PGM image, the bottom row first (y up, as VTK's readers give them).
struct GreyImage {
  int width = 0, height = 0, maxval = 0;
  std::vector<std::uint16_t> value;  // width·height values, value[y·width + x] <= maxval
};

// ASCII ("plain") PGM: "P2", width, height, maxval (1..65535), then width·height decimal
// values <= maxval, the top row first, all separated by whitespace; a '#' starts a
// comment to the end of its line (LF, CR LF or CR) anywhere before the last value.
// Throws std::runtime_error "PATH:LINE: ..." naming the field or value (and for a pixel
// its row and column) for a wrong magic number, a missing, non-numeric or out-of-range
// field or value, too few values, or anything but comments after the last one; more
// than limits::kMaxImagePixels pixels, or more than the file's bytes could hold, are
// refused before any pixel is stored.
GreyImage read_ascii_pgm(const std::string& path);

}  // namespace fdem
