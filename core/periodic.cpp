#include "core/periodic.h"

#include <cmath>

namespace fdem {

double wrap_periodic(double x, double L) {
  x -= L * std::floor(x / L);
  return x >= L ? 0.0 : x;
}

}  // namespace fdem
