#pragma once
// The project's template library: one entry per distinct grain shape (contour, ODEC
// circles, exact mass properties), written by fourier_gen and read by the packing and
// the LIGGGHTS plugin. Text format, documented in docs/formats.md ("Template library").
#include "core/sample_defaults.h"
#include <string>
#include <vector>

#include "core/circle.h"
#include "core/polygon.h"

namespace fdem {

struct TemplateEntry {
  int id = 0;                   // unique, >= 0; referenced by the packing's grains.csv
  double r0 = 0.0;              // mean radius of the Fourier contour (m)
  double thickness = kDefaultThickness;  // prism thickness t (m)
  double density = kDefaultDensity;      // ρ (kg/m³)
  double area = 0.0;            // contour area (m²), > 0
  RigidBodyProperties body;     // mass and inertia of the true contour prism (not the circles)
  Polygon contour;              // grain frame: origin at the area centroid, counter-clockwise
  std::vector<Circle> circles;  // grain frame
  int line = 0;                 // read_template_library: line of its 'template' header
};

// Fills area, body and the frame check from the contour (which must already be centred
// on its area centroid, within 1e-9 r0; throws std::invalid_argument otherwise).
TemplateEntry make_template_entry(int id, const Polygon& contour, double r0,
                                  std::vector<Circle> circles, double thickness = kDefaultThickness,
                                  double density = kDefaultDensity);

// Writes atomically. Throws std::invalid_argument for duplicate ids or entries without
// circles, std::runtime_error for I/O failures.
void write_template_library(const std::string& path, const std::vector<TemplateEntry>& entries);

// Throws std::runtime_error naming the file, line and offending token on any deviation
// from the format (wrong magic/version, counts, non-finite or non-positive values).
std::vector<TemplateEntry> read_template_library(const std::string& path);

}  // namespace fdem
