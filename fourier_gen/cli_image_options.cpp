#include "fourier_gen/cli_image_options.h"

#include "fourier_gen/cli_output.h"

namespace fdem::cli {

void add_image_options(CLI::App* cmd, ImageContourOptions& img, CLI::Option* image) {
  cmd->add_option("--threshold", img.threshold, "iso-level as a fraction of the grey range")
      ->check(CLI::Range(0.01, 0.99))->capture_default_str()->needs(image);
  cmd->add_option("--pixel-size", img.pixel_size, "pixel size (output length unit per pixel)")
      ->check(length_m())->capture_default_str()->needs(image);
  cmd->add_option("--min-pixels", img.min_pixels, "drop outlines enclosing fewer pixels")
      ->check(non_negative())->capture_default_str()->needs(image);
}

}  // namespace fdem::cli
