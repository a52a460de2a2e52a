#pragma once
// PNG preview of a periodic packing: grains filled (periodic images that cross the box
// edge drawn on both sides), ODEC circles outlined when grains are large enough on the image, box [0,Lx)×[0,Ly) filling the image.
#include "core/circle.h"
#include "core/polygon.h"

#include <string>
#include <vector>

namespace fdem {

void write_packing_preview(const std::string& path, const std::vector<Polygon>& contours,
                           const std::vector<std::vector<Circle>>& world_circles, double Lx,
                           double Ly, int width_px = 1200);

}  // namespace fdem
