#include "liggghts_plugin/grain_spheres.h"

#include "liggghts_plugin/liggghts_internals.h"

#include "atom.h"
#include "atom_vec.h"
#include "lammps.h"

#include <cmath>

namespace fdem {

using namespace LAMMPS_NS;

int create_sphere(LAMMPS* lmp, double x, double y, bigint tag, double radius, double mass,
                  int type, double density) {
  Atom* atom = lmp->atom;
  double pos[3] = {x, y, 0.0};
  atom->avec->create_atom(type, pos);
  const int m = atom->nlocal - 1;
  atom->tag[m] = static_cast<int>(tag);
  atom->radius[m] = radius;
  atom->density[m] = density;
  atom->rmass[m] = mass;
  for (int d = 0; d < 3; ++d)
    atom->v[m][d] = atom->omega[m][d] = atom->f[m][d] = atom->torque[m][d] = 0.0;
  internals::set_new_atom_fix_values(lmp, m);
  return m;
}

std::vector<Vec2> create_grain_spheres(LAMMPS* lmp, const PackingGrain& g,
                                       const std::vector<PackingCircle>& circles, bigint tag0,
                                       int type, double density) {
  const double c = std::cos(g.theta), s = std::sin(g.theta);
  std::vector<Vec2> disp(circles.size());
  for (std::size_t k = 0; k < circles.size(); ++k) {
    disp[k] = circle_in_grain_frame(g, circles[k]);
    create_sphere(lmp, g.x + c * disp[k].x() - s * disp[k].y(),
                  g.y + s * disp[k].x() + c * disp[k].y(), tag0 + static_cast<bigint>(k),
                  circles[k].r, g.mass, type, density);
  }
  return disp;
}

}  // namespace fdem
