#pragma once
// Grains a user brings: the contour of a CSV file (cluster --in, analyze --in) or the
// outlines traced in an image (cluster --image, analyze --image), each with what names
// it in an error: the file and its lines, or the image, the grain's number and centroid.
#include <string>
#include <vector>

#include "core/fourier_analysis.h"
#include "core/polygon.h"
#include "fourier_gen/image_contours.h"

namespace fdem {

struct OwnGrain {
  Polygon contour;         // counter-clockwise, in the file's (image's) frame
  std::string name;        // "FILE" or "IMAGE: grain K (centroid (x, y))"
  std::vector<int> lines;  // the file line of each vertex; empty for a traced outline
};

// read_contour_csv with the lines kept.
OwnGrain read_own_grain_csv(const std::string& path);

// image_grain_contours, one grain per outline, numbered as analyze --grains numbers them,
// and how many grains were dropped for touching the image border; throws
// std::runtime_error naming the image (and what was dropped) if it has no whole grain.
struct OwnImageGrains {
  std::vector<OwnGrain> grains;
  int cut_by_border = 0;
};
OwnImageGrains read_own_grains_image(const std::string& path, const ImageContourOptions& opt);

// analyze_contour, with a NotStarShaped contour refused as std::runtime_error
// "NAME: not star-shaped: ..." naming each vertex by its file line (or its coordinates
// for a traced outline), then `advice` if not empty.
ContourAnalysis analyze_own_grain(const OwnGrain& g, int n_angles = 128, int n_max = 64,
                                  const std::string& advice = "");

}  // namespace fdem
