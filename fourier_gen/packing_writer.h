#pragma once
// Writes a packing folder (docs/formats.md "Packing folder"): packing.json, grains.csv,
// contours.csv, circles.csv, template_library.txt, sample.vtp, circles.vtp, preview.png.
#include "fourier_gen/packing.h"

#include <nlohmann/json.hpp>

#include <string>

namespace fdem {

// Everything is written into a temporary sibling folder that is renamed onto `dir` at
// the end, so a failure leaves no half-written packing folder. `meta` (seed, spectrum,
// ODEC and generator parameters, statistics) is stored in packing.json next to the keys
// the writer sets itself (format, version, n_grains, Lx, Ly, thickness, density, files).
// An existing `dir` is an error unless `replace`. Requires cluster_packing() first.
void write_packing_folder(const PackedSample& s, const nlohmann::json& meta, const std::string& dir,
                          bool replace);

// World position of a grain-frame circle: R(theta)·c + centroid.
Circle world_circle(const PackedGrain& g, const Circle& c);

}  // namespace fdem
