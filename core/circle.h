#pragma once
// A disc of an ODEC cluster, in the frame of its grain (origin at the area centroid).
#include "core/polygon.h"

namespace fdem {

struct Circle {
  Vec2 c{0.0, 0.0};
  double r = 0.0;
};

}  // namespace fdem
