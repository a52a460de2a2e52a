#pragma once
// Writes a packing folder (docs/formats.md "Packing folder"): packing.json, grains.csv,
// contours.csv, circles.csv, template_library.txt, sample.vtp, circles.vtp, preview.png.
#include "fourier_gen/packing.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace fdem {

// Everything is written into a temporary sibling folder that is renamed onto `dir` at
// the end, so a failure leaves no half-written packing folder. `meta` (seed, spectrum,
// ODEC and generator parameters, statistics) is stored in packing.json next to the keys
// the writer sets itself (format, version, n_grains, Lx, Ly, thickness, density, files).
// `dir` is checked with check_packing_target() first. Requires cluster_packing() first.
// Checks throw_if_interrupted() (fourier_gen/interrupt.h) between files: an
// interruption removes the temporary folder and leaves `dir` as it was.
void write_packing_folder(const PackedSample& s, const nlohmann::json& meta, const std::string& dir,
                          bool replace);

// The one way a packing folder is written (pack, restate): `write(tmp)` fills a temporary
// sibling folder .DIR.tmpPID, which is then renamed onto `dir`; a replaced folder is
// moved aside first and removed once the new one is in place. So `dir` is replaced
// whole (no file of the old folder stays) or not at all. `dir` is checked with
// check_packing_target() before and again after writing; whatever throws, the temporary
// folder is removed and the exception propagates.
void write_folder_atomically(const std::string& dir, bool replace,
                             const std::function<void(const std::filesystem::path& tmp)>& write);

// The files a packing folder holds (docs/formats.md), packing.json first.
const std::vector<std::string>& packing_file_names();

// Throws std::runtime_error naming the folder unless `dir` can receive a packing folder:
// its parent folder must exist (it is not created); an existing `dir` is an error unless
// `replace`, and even then it must be a packing folder (packing.json with
// "format": "fdem_packing") holding nothing but the packing's own files, so that
// --force never deletes anything else. Symbolic links and non-folders are refused.
void check_packing_target(const std::string& dir, bool replace);

// Empty if `dir` is a replaceable packing folder, else why not (for messages).
std::string why_not_a_packing_folder(const std::string& dir);

// Temporary folders .NAME.tmpPID (and .NAME.oldPID) next to `dir` that a killed `pack`
// left behind: those whose process is no longer running and that hold only packing
// files are removed (an .old folder only if `dir` exists, i.e. it was replaced). Returns
// one line per folder found, saying what was done and why.
std::vector<std::string> remove_stale_packing_temporaries(const std::string& dir);

// World position of a grain-frame circle: R(theta)·c + centroid.
Circle world_circle(const PackedGrain& g, const Circle& c);

}  // namespace fdem
