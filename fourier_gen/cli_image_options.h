#pragma once
// The options of a traced image shared by analyze --image and cluster --image.
#include <CLI/CLI.hpp>

#include "fourier_gen/image_contours.h"

namespace fdem::cli {

// --threshold, --pixel-size, --min-pixels into `img`, each needing the option `image`.
void add_image_options(CLI::App* cmd, ImageContourOptions& img, CLI::Option* image);

}  // namespace fdem::cli
