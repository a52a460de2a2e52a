#include "liggghts_plugin/fdem_insert.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/fdem_integrator.h"
#include "liggghts_plugin/fix_fdem_nve_disc.h"
#include "liggghts_plugin/fix_fdem_packing.h"
#include "liggghts_plugin/fix_fdem_rigid2d.h"
#include "liggghts_plugin/liggghts_internals.h"

#include "core/packing_validation.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_multisphere.h"
#include "force.h"
#include "modify.h"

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
// How far (relative to its radius) a disc's circle may lie from the grain's centroid.
constexpr double kDiscCentreTolerance = 1e-6;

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

// The spheres of one grain owned by this rank, tags tag0.., at exactly the positions the
// integrator regenerates from the body, x + R(θ)·d; returns the offsets d (body frame) in
// circle order. The caller makes them a body.
std::vector<fdem::Vec2> create_grain_spheres(LAMMPS* lmp, const fdem::PackingGrain& g,
                                             const std::vector<fdem::PackingCircle>& circles,
                                             bigint tag0, int type, double density) {
  Atom* atom = lmp->atom;
  const double c = std::cos(g.theta), s = std::sin(g.theta);
  std::vector<fdem::Vec2> disp(circles.size());
  for (std::size_t k = 0; k < circles.size(); ++k) {
    disp[k] = fdem::circle_in_grain_frame(g, circles[k]);
    double x[3] = {g.x + c * disp[k].x() - s * disp[k].y(),
                   g.y + s * disp[k].x() + c * disp[k].y(), 0.0};
    atom->avec->create_atom(type, x);
    const int m = atom->nlocal - 1;
    atom->tag[m] = static_cast<int>(tag0 + static_cast<bigint>(k));
    atom->radius[m] = circles[k].r;
    atom->density[m] = density;
    atom->rmass[m] = g.mass;  // LIGGGHTS convention: every sphere carries the body mass
    for (int d = 0; d < 3; ++d)
      atom->v[m][d] = atom->omega[m][d] = atom->f[m][d] = atom->torque[m][d] = 0.0;
    fdem::internals::set_new_atom_fix_values(lmp, m);
  }
  return disp;
}

// One grain owned by this rank as a multisphere body: its spheres and its body (tag
// grain id + 1, set by finish_insertion).
void insert_grain(LAMMPS* lmp, FixMultisphere& fms, const fdem::PackingGrain& g,
                  const std::vector<fdem::PackingCircle>& circles, bigint tag0, int type,
                  double density) {
  const int first_local = lmp->atom->nlocal;
  const std::vector<fdem::Vec2> d = create_grain_spheres(lmp, g, circles, tag0, type, density);
  const double c = std::cos(g.theta), s = std::sin(g.theta);
  // Quasi-2D: translation in x, y and rotation about z only; z is a principal axis by
  // construction. The in-plane moments never act (tflag), they only need to be > 0.
  fdem::internals::MultisphereBody body;
  body.nspheres = static_cast<int>(circles.size());
  body.xcm[0] = g.x;
  body.xcm[1] = g.y;
  body.mass = g.mass;
  body.density = density;
  body.atom_type = type;
  body.inertia[0] = body.inertia[1] = 0.5 * g.inertia;
  body.inertia[2] = g.inertia;
  body.ex[0] = c;
  body.ex[1] = s;
  body.ey[0] = -s;
  body.ey[1] = c;
  body.ez[2] = 1.0;
  body.fflag[0] = body.fflag[1] = true;
  body.tflag[2] = true;
  std::vector<double> disp(3 * circles.size());
  std::vector<double*> disp_rows(circles.size());
  for (std::size_t k = 0; k < circles.size(); ++k) {
    disp[3 * k] = d[k].x();
    disp[3 * k + 1] = d[k].y();
    disp[3 * k + 2] = 0.0;
    disp_rows[k] = &disp[3 * k];
    body.r_bound = std::max(body.r_bound, d[k].norm() + circles[k].r);
  }
  body.displace = disp_rows.data();
  fdem::internals::add_multisphere_body(fms, body);
  const int body_tag = g.id + 1;
  for (std::size_t k = 0; k < circles.size(); ++k)
    fms.set_body_displace(first_local + static_cast<int>(k), disp_rows[k], body_tag, 1.0);
}

// One grain owned by this rank as a body of fix fdem/rigid2d (which every rank has set
// from the packing already): its spheres, each told its body and offset.
void insert_rigid_grain(LAMMPS* lmp, FixFdemRigid2d& rigid, const fdem::PackingGrain& g,
                        const std::vector<fdem::PackingCircle>& circles, bigint tag0, int type,
                        double density) {
  const int first_local = lmp->atom->nlocal;
  const std::vector<fdem::Vec2> d = create_grain_spheres(lmp, g, circles, tag0, type, density);
  for (std::size_t k = 0; k < d.size(); ++k)
    rigid.add_sphere(first_local + static_cast<int>(k), g.id, d[k].x(), d[k].y());
}

// Every rank holds every fdem/rigid2d body, body k = grain k.
void create_rigid_bodies(FixFdemRigid2d& rigid, const fdem::Packing& pk) {
  rigid.create_bodies(static_cast<int>(pk.grains.size()));
  for (const fdem::PackingGrain& g : pk.grains)
    rigid.set_body(g.id, g.x, g.y, g.theta, g.mass, g.inertia);
}

// One grain owned by this rank as a plain sphere (fix fdem/nve/disc): the grain's one
// circle, tag grain id + 1 (the body id of body_access.h), with the grain's mass, polar
// inertia and orientation, in the plane at rest.
// (require_discs has checked that the circle sits at the grain's centroid.)
void insert_disc(LAMMPS* lmp, FixFdemNveDisc& discs, const fdem::PackingGrain& g,
                 const fdem::PackingCircle& circle, int type, double density) {
  Atom* atom = lmp->atom;
  double x[3] = {g.x, g.y, 0.0};
  atom->avec->create_atom(type, x);
  const int m = atom->nlocal - 1;
  atom->tag[m] = g.id + 1;
  atom->radius[m] = circle.r;
  atom->density[m] = density;
  atom->rmass[m] = g.mass;
  for (int d = 0; d < 3; ++d)
    atom->v[m][d] = atom->omega[m][d] = atom->f[m][d] = atom->torque[m][d] = 0.0;
  fdem::internals::set_new_atom_fix_values(lmp, m);
  discs.inertia(m) = g.inertia;
  discs.angle(m) = g.theta;
}

// What a LIGGGHTS insertion does after creating atoms (and bodies, liggghts_internals.h):
// the global atom count and the atom map; for multisphere bodies, their tags (the grain
// ids + 1, set before add_body_finalize so that it assigns none); and keeping the
// per-atom values (body ids, or the discs' inertia and orientation) through the first
// setup.
void finish_insertion(LAMMPS* lmp, const fdem::BodyView& bodies,
                      const std::vector<int>& local_body_tags, bigint nspheres_all) {
  FixMultisphere* fms = bodies.multisphere();
  if (fms)
    fdem::internals::set_last_body_tags(lmp, *fms, local_body_tags.data(),
                                        static_cast<int>(local_body_tags.size()));
  fdem::internals::set_global_atom_count(lmp, nspheres_all);
  Atom* atom = lmp->atom;
  if (atom->map_style) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }
  if (fms) {
    fms->add_body_finalize();
    fdem::internals::keep_inserted_values(*fms);
  } else if (FixFdemRigid2d* rigid = bodies.rigid2d()) {
    fdem::internals::keep_inserted_values(*rigid);
  } else {
    fdem::internals::keep_inserted_values(bodies.discs()->property());
  }
}

// Plain spheres (fix fdem/nve/disc) need a disc packing: one circle per grain, at the
// grain's centre of mass, since the sphere is the body (a disc's circle sits there up to
// the outline polygon's round-off). Every rank checks the whole packing.
void require_discs(LAMMPS* lmp, const fdem::Packing& pk, const std::string& dir) {
  if (const fdem::PackingGrain* g = fdem::first_clump(pk))
    lmp->error->all(FLERR, fmt::format("{}: grain {} of {} has {} circles: plain spheres (fix "
                                       "fdem/nve/disc) need one circle per grain (a D3 = 0 "
                                       "packing); use -var integrator multisphere or auto",
                                       kCmd, g->id, dir, pk.circles[g->id].size()).c_str());
  for (const fdem::PackingGrain& g : pk.grains) {
    const auto& circles = pk.circles[g.id];
    const double offset = fdem::circle_in_grain_frame(g, circles[0]).norm();
    if (offset > kDiscCentreTolerance * circles[0].r)
      lmp->error->all(FLERR, fmt::format("{}: grain {} of {} (circles.csv line {}): its circle "
                                         "lies {} m from the grain's centroid, where a plain "
                                         "sphere must sit; use -var integrator multisphere",
                                         kCmd, g.id, dir, circles[0].line, offset).c_str());
  }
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
  const fdem::BodyView bodies(lmp, kCmd);

  const fdem::Packing pk = read_valid_packing(lmp, dir);
  if (bodies.discs()) require_discs(lmp, pk, dir);
  set_periodic_cell(lmp, pk);
  if (bodies.rigid2d()) create_rigid_bodies(*bodies.rigid2d(), pk);

  // Sphere tags: 1.. in grain order, so they do not depend on the number of ranks.
  bigint first_tag = 1;
  bigint nspheres_all = 0;
  for (const auto& cs : pk.circles) nspheres_all += static_cast<bigint>(cs.size());
  std::vector<int> local_body_tags;
  for (const fdem::PackingGrain& g : pk.grains) {
    const auto& circles = pk.circles[g.id];
    const bigint tag0 = first_tag;
    first_tag += static_cast<bigint>(circles.size());
    if (!owns(domain, g.x, g.y)) continue;
    if (bodies.discs())
      insert_disc(lmp, *bodies.discs(), g, circles[0], type, pk.density);
    else if (bodies.rigid2d())
      insert_rigid_grain(lmp, *bodies.rigid2d(), g, circles, tag0, type, pk.density);
    else
      insert_grain(lmp, *bodies.multisphere(), g, circles, tag0, type, pk.density);
    local_body_tags.push_back(g.id + 1);
  }
  finish_insertion(lmp, bodies, local_body_tags, nspheres_all);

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
