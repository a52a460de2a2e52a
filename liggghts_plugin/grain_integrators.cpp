#include "liggghts_plugin/grain_integrators.h"

#include "liggghts_plugin/multisphere_bodies.h"

namespace fdem {

// discs first: a disc packing runs fastest as plain spheres; rigid2d, the planar engine,
// for clumps; multisphere, LIGGGHTS's 3D clumps, kept as the independent cross-check.
const std::vector<GrainIntegrator>& grain_integrators() {
  static const std::vector<GrainIntegrator> table = {
      {"discs", "spheres", "fdem/nve/disc", true, false, nullptr},
      {"rigid2d", nullptr, "fdem/rigid2d", false, true, nullptr},
      {"multisphere", nullptr, "multisphere", false, true, &MultisphereBodies::adapt},
  };
  return table;
}

const GrainIntegrator* find_grain_integrator(const std::string& name) {
  for (const GrainIntegrator& g : grain_integrators())
    if (name == g.name || (g.old_name && name == g.old_name)) return &g;
  return nullptr;
}

std::string grain_integrator_names() {
  const std::vector<GrainIntegrator>& all = grain_integrators();
  std::string s;
  for (std::size_t k = 0; k < all.size(); ++k)
    s += std::string(k == 0 ? "" : k + 1 == all.size() ? " or " : ", ") + all[k].name;
  return s;
}

}  // namespace fdem
