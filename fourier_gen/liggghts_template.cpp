#include "fourier_gen/liggghts_template.h"

#include <stdexcept>

#include <fmt/format.h>

#include "core/atomic_file.h"

namespace fdem {

void write_liggghts_spheres_file(const std::string& path, const std::vector<Circle>& circles) {
  if (circles.empty()) throw std::invalid_argument(fmt::format("{}: no spheres to write", path));
  write_file_atomically(path, [&](std::ostream& out) {
    for (const Circle& c : circles) out << fmt::format("{} {} 0 {}\n", c.c.x(), c.c.y(), c.r);
  });
}

std::string liggghts_particletemplate_line(const LiggghtsTemplateSpec& s, const RigidBodyProperties& b) {
  if (s.n_spheres < 1 || s.spheres_file.empty())
    throw std::invalid_argument("particletemplate/multisphere: need a spheres file and >= 1 sphere");
  const double* I = b.inertia_tensor;
  return fmt::format(
      "fix {} all particletemplate/multisphere {} atom_type {} density constant {} nspheres {} "
      "ntry 1000000 spheres file {} scale 1.0 type {} mass {} inertia_tensor {} {} {} {} {} {} "
      "use_density fflag on on off tflag off off on",
      s.fix_id, s.seed, s.atom_type, s.density, s.n_spheres, s.spheres_file, s.multisphere_type, b.mass,
      I[0], I[1], I[2], I[3], I[4], I[5]);
}

}  // namespace fdem
