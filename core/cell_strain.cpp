#include "core/cell_strain.h"

namespace fdem {

CellStrain cell_strain(double lx, double ly, double lx0, double ly0) {
  return {1.0 - ly / ly0, 1.0 - (lx * ly) / (lx0 * ly0)};
}

}  // namespace fdem
