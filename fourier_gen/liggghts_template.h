#pragma once
// A clustered grain as a stock LIGGGHTS multisphere template: the `spheres file` and the
// matching `fix particletemplate/multisphere` command (docs/formats.md).
#include "core/sample_defaults.h"
#include <string>
#include <vector>

#include "core/circle.h"
#include "core/polygon.h"

namespace fdem {

// One sphere per line, "x y z r" with z = 0 (quasi-2D), grain frame. Written atomically.
void write_liggghts_spheres_file(const std::string& path, const std::vector<Circle>& circles);

struct LiggghtsTemplateSpec {
  std::string fix_id = "pts1";
  long seed = 15485863;        // LIGGGHTS wants a prime > 10000
  int atom_type = 1;
  int multisphere_type = 1;
  double density = kDefaultDensity;
  std::string spheres_file;    // as it should appear in the LIGGGHTS input
  int n_spheres = 0;
};

// The fix line, with mass and inertia_tensor of the true contour prism (not of the
// spheres), use_density (volume = mass / density = area × thickness), fflag on on off and
// tflag off off on so bodies translate in x, y and rotate about z only.
std::string liggghts_particletemplate_line(const LiggghtsTemplateSpec& spec, const RigidBodyProperties& body);

}  // namespace fdem
