#include "core/planar_stencil.h"

#include <cstdlib>

namespace fdem {

int keep_in_plane_offsets(int* offsets, int n, int mbinx, int mbiny) {
  const long layer = static_cast<long>(mbinx) * mbiny;
  int kept = 0;
  for (int s = 0; s < n; ++s)
    // k = 0 exactly when the offset is its own in-plane part, |offset| < layer / 2.
    if (2 * std::labs(static_cast<long>(offsets[s])) < layer) offsets[kept++] = offsets[s];
  return kept;
}

}  // namespace fdem
