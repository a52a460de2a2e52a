#include "liggghts_plugin/fdem_insert.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/fix_fdem_packing.h"
#include "liggghts_plugin/liggghts_internals.h"

#include "core/packing_validation.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

constexpr const char* kCmd = "fdem/insert";

bool owns(const Domain* d, double x, double y) {
  return x >= d->sublo[0] && x < d->subhi[0] && y >= d->sublo[1] && y < d->subhi[1];
}

// The same validation as `fourier_gen check` (core/packing_validation.h): a folder that
// check rejects is never run. Every rank reads and checks the folder, so all of them reach
// error->all together.
fdem::Packing read_valid_packing(LAMMPS* lmp, const std::string& dir) {
  fdem::PackingCheck checked = fdem::check_packing(dir);
  if (!checked.problems.empty()) {
    std::string list = fdem::problems_text(checked.problems, 20);
    list.pop_back();  // the final newline: error->all appends " (file:line)"
    lmp->error->all(FLERR, fmt::format("fdem/insert: {} is not a valid packing folder ({} problem{}, the "
                                       "ones `fourier_gen check` reports; docs/formats.md):\n{}",
                                       dir, checked.problems.size(),
                                       checked.problems.size() == 1 ? "" : "s", list).c_str());
  }
  return std::move(checked.packing);
}

// The packing defines the periodic cell: x in [0,Lx), y in [0,Ly); z is the script's and
// must hold every sphere.
void set_periodic_cell(LAMMPS* lmp, const fdem::Packing& pk) {
  Domain* domain = lmp->domain;
  double rmax = 0.0;
  for (const auto& cs : pk.circles)
    for (const auto& c : cs) rmax = std::max(rmax, c.r);
  if (domain->boxlo[2] > -rmax || domain->boxhi[2] < rmax)
    lmp->error->all(FLERR, fmt::format("fdem/insert: box z extent [{}, {}] must contain ±(largest "
                                       "circle radius) {} around z = 0", domain->boxlo[2],
                                       domain->boxhi[2], rmax).c_str());
  domain->boxlo[0] = 0.0;
  domain->boxhi[0] = pk.Lx;
  domain->boxlo[1] = 0.0;
  domain->boxhi[1] = pk.Ly;
  domain->set_initial_box();
  domain->set_global_box();
  lmp->comm->setup();
  domain->set_local_box();
}

// What a LIGGGHTS insertion does after creating atoms (liggghts_internals.h): the global
// atom count and the atom map; then the integrator's own ending (body tags, keeping the
// per-atom values through the first setup).
void finish_insertion(LAMMPS* lmp, fdem::GrainBodies& bodies, bigint nspheres_all) {
  fdem::internals::set_global_atom_count(lmp, nspheres_all);
  Atom* atom = lmp->atom;
  if (atom->map_style) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }
  bodies.end_insertion();
}

}  // namespace

// Syntax: fdem/insert DIR type T
void FdemInsert::command(int narg, char** arg) {
  if (narg != 3 || std::strcmp(arg[1], "type") != 0)
    error->all(FLERR, "Illegal fdem/insert command: expected 'fdem/insert DIR type T'");
  const std::string dir = arg[0];
  const int type = force->inumeric(FLERR, arg[2]);
  if (type < 1 || type > atom->ntypes)
    error->all(FLERR, fmt::format("Illegal fdem/insert command: type {} out of range 1..{}",
                                  type, atom->ntypes).c_str());
  if (!domain->box_exist) error->all(FLERR, "fdem/insert: create the box first (create_box)");
  if (atom->natoms != 0)
    error->all(FLERR, "fdem/insert: the box must be empty (sphere tags follow grain order)");
  if (!atom->tag_enable) error->all(FLERR, "fdem/insert: atoms need IDs (atom_modify id yes)");
  if (domain->dimension != 3 || !domain->xperiodic || !domain->yperiodic)
    error->all(FLERR, "fdem/insert: needs dimension 3 and a box periodic in x and y");
  const fdem::BodyView view(lmp, kCmd);
  fdem::GrainBodies& bodies = *view;

  const fdem::Packing pk = read_valid_packing(lmp, dir);
  set_periodic_cell(lmp, pk);
  bodies.begin_insertion(pk, dir);

  // Sphere tags: 1.. in grain order, so they do not depend on the number of ranks.
  bigint first_tag = 1;
  bigint nspheres_all = 0;
  for (const auto& cs : pk.circles) nspheres_all += static_cast<bigint>(cs.size());
  for (const fdem::PackingGrain& g : pk.grains) {
    const auto& circles = pk.circles[g.id];
    const bigint tag0 = first_tag;
    first_tag += static_cast<bigint>(circles.size());
    if (owns(domain, g.x, g.y)) bodies.insert_grain(g, circles, tag0, type, pk.density);
  }
  finish_insertion(lmp, bodies, nspheres_all);

  // The packing is the one source of the sample's thickness and density: the styles that
  // need them read this record (fix fdem/packing, also kept in restart files).
  fdem::record_packing(lmp, pk.thickness, pk.density, dir + "/packing.json");

  bigint nlocal = atom->nlocal, ncheck = 0;
  MPI_Allreduce(&nlocal, &ncheck, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (ncheck != nspheres_all)
    error->all(FLERR, fmt::format("fdem/insert: {} spheres created, expected {} (a grain "
                                  "centroid outside every sub-domain?)", ncheck,
                                  nspheres_all).c_str());
  if (comm->me == 0) {
    const std::string msg = fmt::format(
        "fdem/insert: {} grains, {} spheres from {} (Lx = {} m, Ly = {} m, t = {} m, "
        "density {} kg/m^3)\n",
        pk.grains.size(), nspheres_all, dir, pk.Lx, pk.Ly, pk.thickness, pk.density);
    if (screen) std::fputs(msg.c_str(), screen);
    if (logfile) std::fputs(msg.c_str(), logfile);
  }
}
