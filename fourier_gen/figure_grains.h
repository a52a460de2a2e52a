#pragma once
// Pictures of grains and their ODEC circles: VTK PolyData files for ParaView and a PNG
// drawn by gnuplot (pngcairo if available, else png).
#include <string>
#include <vector>

#include "core/circle.h"
#include "core/polygon.h"

namespace fdem {

struct FigureGrain {
  std::string label;            // panel title, e.g. "(c) D_3 = 0.12"
  Polygon contour;              // grain frame
  std::vector<Circle> circles;  // grain frame
};

// contours.vtp: one closed polyline per grain; circles.vtp: one closed 72-gon per circle.
// Cell data "grain" (index) in both and "radius" in circles.vtp. Grain k is shifted by
// k · spacing along x so the grains sit side by side. Written atomically.
void write_grains_vtp(const std::string& contours_path, const std::string& circles_path,
                      const std::vector<FigureGrain>& grains, double spacing);

// A panel's title: "LABEL  (1 circle)", "LABEL  (12 circles)".
std::string panel_title(const FigureGrain& g);

// One panel per grain (contour line + filled circles), equal axis scales. Runs gnuplot;
// throws std::runtime_error with gnuplot's exit status if it fails. Written atomically.
void plot_grains_png(const std::string& png_path, const std::vector<FigureGrain>& grains);

}  // namespace fdem
