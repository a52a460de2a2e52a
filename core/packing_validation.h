#pragma once
// The one validation of a packing folder (docs/formats.md "Packing folder", "What is
// checked"), shared by `fourier_gen check` and the plugin's fdem/insert, so that the
// DEM never runs a packing that check rejects. LIGGGHTS-free.
//
// check_packing reads the folder (core/packing_reader.h: file structure) and then
// checks that its files agree with each other:
//  - packing.json: "format" = "fdem_packing", "format_version" = 1; every file listed in
//    "files" exists (the data files under their standard names); "stats" (when given)
//    agree with grains.csv and circles.csv (r0 range and mean, solid fraction, circles
//    per grain);
//  - grains.csv: mass = area·thickness·density; inertia ≥ the polar moment of each of
//    the grain's circles (they lie inside it) and ≥ mass·area/(2π) (a disc has the least
//    polar moment for its area); no circle larger than the grain;
//  - contours.csv (if present; `require_contours` makes it compulsory): simple,
//    counter-clockwise, area, centroid, polar moment · t · ρ and mean radius (≈ r0)
//    agree with grains.csv, no larger than the box; every circle inside its grain's
//    contour; no two contours share a point, periodic images included (exact test,
//    core/overlap_check.h);
//  - template_library.txt (if present): one template per grain, template id = grain id,
//    with the grain's r0, area, mass, inertia, thickness, density, circles (grain
//    frame) and contour.
// Files that packing.json lists are compulsory; contours.csv and template_library.txt
// are optional otherwise (the hand-made test packings of tests/plugin have neither).
#include "core/overlap_check.h"
#include "core/packing_reader.h"

#include <string>
#include <vector>

namespace fdem {

struct PackingProblem {
  std::string file;  // path of the file (DIR/name)
  int line = 0;      // 1-based line of the file; 0: the file as a whole
  std::string what;  // what is wrong, with the value(s)
  std::string message() const;  // "file:line: what" ("file: what" if line is 0)
};

struct PackingCheckOptions {
  bool require_contours = false;  // contours.csv must exist even if packing.json does not list it
};

struct PackingCheck {
  Packing packing;             // as read; complete only if `readable`
  bool readable = false;       // read_packing succeeded (else problems holds its error)
  bool contours_checked = false;  // contours.csv was read and tested (incl. overlaps)
  std::vector<Overlap> overlaps;  // overlapping contours (each also a problem)
  std::vector<PackingProblem> problems;  // empty: the folder is consistent
};

// Tolerances, relative: values that are computed from one another (mass from area,
// contour properties, template entries, stats) must agree to kRelTol; circles may leave
// their contour by at most kRelTol·r0; r0 must be within kR0Tol of the mean distance
// of the contour's vertices from its centroid (measured: < 0.6 % for D3 up to 0.4; the
// polar centre of a Fourier contour is near, not at, its centroid).
constexpr double kPackingRelTol = 1e-6;
constexpr double kPackingR0Tol = 0.05;

// Reads and checks the packing folder DIR; never throws for a bad folder (the problems
// say what is wrong), only for lack of memory.
PackingCheck check_packing(const std::string& dir, const PackingCheckOptions& opt = {});

// The first `max_lines` problems, one per line, each prefixed by `indent`, then
// "... and N more" if there are more.
std::string problems_text(const std::vector<PackingProblem>& problems, std::size_t max_lines = 20,
                          const std::string& indent = "  ");

}  // namespace fdem
