#pragma once
// ParaView files of a packing: grain contours as polygons, ODEC circles as points with a
// radius (glyph them with a Sphere/Disk source, "Scale by radius").
#include "core/circle.h"
#include "core/polygon.h"

#include <string>
#include <vector>

namespace fdem {

// Contours in world coordinates (z = 0), cell data "id" and "r0". Not atomic by itself:
// the packing writer writes into a temporary folder.
void write_contours_vtp(const std::string& path, const std::vector<Polygon>& contours,
                        const std::vector<double>& r0);

// circles[i]: grain i's circles in world coordinates; point data "id" and "radius".
void write_circles_vtp(const std::string& path, const std::vector<std::vector<Circle>>& circles);

}  // namespace fdem
