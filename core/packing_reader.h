#pragma once
// LIGGGHTS-free reader of a packing folder written by `fourier_gen pack`
// (docs/formats.md "Packing folder"). Used by `fourier_gen check`, the LIGGGHTS plugin
// (fdem/insert) and postproc, so that every stage reads the same files the same way.
//
// Conventions (all SI: metres, kg, kg·m²):
//  - Grain ids are 0..N-1; grains[i].id == i. The plugin's multisphere body of grain i
//    is body i+1 (LIGGGHTS ids are 1-based).
//  - (x, y) is the grain's area centroid (its centre of mass), wrapped into
//    [0,Lx) × [0,Ly). theta is the orientation of the grain frame:
//      world = R(theta) · grain_frame + (x, y),
//    the grain frame having its origin at the centroid.
//  - Circles and contours are in world coordinates, NOT wrapped: they lie around the
//    grain's (x, y) and may stick out of the box; wrap them yourself if needed.
//    circle_in_grain_frame() gives the body-frame position.
//  - mass and inertia (about z through the centroid) are those of the true contour
//    prism of the packing's thickness and density, not of the circles.
#include "core/csv_table.h"
#include "core/polygon.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fdem {

struct PackingGrain {
  int id = 0;
  double x = 0, y = 0;      // area centroid, world (m), inside [0,Lx)×[0,Ly)
  double theta = 0;         // orientation (rad)
  double r0 = 0;            // mean polar radius of the Fourier contour (m)
  double area = 0;          // contour area (m²)
  double mass = 0;          // area · thickness · density (kg)
  double inertia = 0;       // polar moment about the centroid · thickness · density
  int line = 0;             // its line in grains.csv (for messages)
};

struct PackingCircle {
  int id = 0;               // grain id
  double x = 0, y = 0, r = 0;  // world coordinates (m), not wrapped
  int line = 0;             // its line in circles.csv (for messages)
};

struct Packing {
  double Lx = 0, Ly = 0;       // periodic box [0,Lx)×[0,Ly) (m)
  double thickness = 0;        // quasi-2D thickness t (m), from packing.json (required)
  double density = 0;          // grain density ρ (kg/m³), from packing.json (required)
  std::vector<PackingGrain> grains;                 // grains[i].id == i
  std::vector<std::vector<PackingCircle>> circles;  // circles[i]: the circles of grain i
  std::vector<Polygon> contours;  // contours[i], world, CCW; empty if not read
  std::vector<int> contour_lines; // line of the first vertex of contours[i] in contours.csv
  nlohmann::json meta;            // packing.json as read (seed, spectrum, ODEC, version...)
};

// What read_packing throws: what() is "file:line: problem" (or "file: problem" when line
// is 0), with the parts kept for callers that list them; the CSV reader's errors are
// passed on as one.
struct PackingError : CsvError {
  using CsvError::CsvError;
};

struct PackingReadOptions {
  bool contours = true;  // also read contours.csv (check_packing: when the file exists)
};

// DIR/packing.json alone: the box, the sample's thickness and density, the grain count.
// Throws PackingError for a missing or invalid file, or a missing or non-positive value.
struct PackingSample {
  double Lx = 0, Ly = 0, thickness = 0, density = 0;
  double n_grains = 0;  // a positive integer, kept as read: it may exceed any file's rows
  nlohmann::json meta;
};
PackingSample read_packing_sample(const std::string& dir);

// Reads DIR/packing.json, DIR/grains.csv, DIR/circles.csv (and DIR/contours.csv).
// CSV columns are found by header name (extra columns are ignored). Throws
// PackingError naming file:line and the offending value for: missing file or
// column, malformed or non-finite number, duplicate or missing grain id, a circle or
// contour vertex whose id is not a grain, a grain without circles, N different from
// packing.json "n_grains", a centroid outside [0,Lx)×[0,Ly), non-positive
// r0/area/mass/inertia/r, or a contour with fewer than 3 vertices. This is the file
// structure only: whether the values agree with each other (mass with area, circles
// inside their contour, no overlaps, ...) is core/packing_validation.h.
Packing read_packing(const std::string& dir, const PackingReadOptions& opt = {});

// Circle centre in the grain frame: R(-theta) · (c - (x, y)).
Vec2 circle_in_grain_frame(const PackingGrain& g, const PackingCircle& c);

}  // namespace fdem
