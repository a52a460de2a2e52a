#include "liggghts_plugin/fix_fdem_nve_disc.h"

#include "liggghts_plugin/fdem_integrator.h"
#include "liggghts_plugin/grain_spheres.h"
#include "liggghts_plugin/liggghts_internals.h"
#include "liggghts_plugin/style_timer.h"

#include "core/packing_reader.h"

#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include <fmt/format.h>

#include <cmath>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/nve/disc";
// How far (relative to its radius) a disc's circle may lie from the grain's centroid.
constexpr double kDiscCentreTolerance = 1e-6;
}

// Why not fix nve/sphere: in a 3D box (which the insertion and the z walls need) it
// integrates ω with I = 0.4 m r², a solid sphere's, 20 % below a disc prism's 0.5 m r²,
// and keeps no orientation. This fix integrates the packing's polar inertia, and only
// the planar degrees of freedom: z, v_z, ω_x, ω_y are never written, so spheres created
// with z = 0 and zero out-of-plane motion stay exactly in the plane.
//
// fix ID group fdem/nve/disc
FixFdemNveDisc::FixFdemNveDisc(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 3)
    error->all(FLERR, fmt::format("Illegal {} command: expected 'fix ID group fdem/nve/disc' "
                                  "(no arguments)", kStyle).c_str());
  if (!atom->sphere_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, fmt::format("{} needs atom_style granular (radius, rmass, omega, "
                                  "torque)", kStyle).c_str());
  time_integrate = 1;
}

int FixFdemNveDisc::setmask() { return INITIAL_INTEGRATE | FINAL_INTEGRATE; }

FixPropertyAtom& FixFdemNveDisc::property() const {
  if (!property_) {
    Fix* f = modify->find_fix_property(kProperty, "property/atom", "vector", 2, 0, kStyle, false);
    property_ = dynamic_cast<FixPropertyAtom*>(f);
    if (!property_)
      error->all(FLERR, fmt::format("{} needs 'fix ID all property/atom {} vector yes no no 0 "
                                    "0' defined before it (input_scripts/"
                                    "in.fdem_integrator_discs)", kStyle, kProperty).c_str());
  }
  return *property_;
}

double** FixFdemNveDisc::values() const { return property().array_atom; }

void FixFdemNveDisc::init() {
  property_ = nullptr;  // found again: the fix list may have changed between runs
  double** const p = values();
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & groupbit) && !(p[i][0] > 0.0))
      error->one(FLERR, fmt::format("{}: atom {} has polar inertia {} (insert the packing "
                                    "with fdem/insert)", kStyle, atom->tag[i],
                                    p[i][0]).c_str());
  dtv_ = update->dt;
  dtf_ = 0.5 * update->dt * force->ftm2v;
}

// Velocity Verlet: the opening half kick, the drift of x, y and θ; the closing half kick.
void FixFdemNveDisc::initial_integrate(int) {
  const fdem::ScopedStyleTime timer(kStyle);
  const int* mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    fdem::PlanarBody b = body(i);
    fdem::half_kick(b, dtf_);
    fdem::drift(b, dtv_);
    store(i, b);
  }
}

void FixFdemNveDisc::final_integrate() {
  const fdem::ScopedStyleTime timer(kStyle);
  half_kick();
}

void FixFdemNveDisc::half_kick() {
  const int* mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    fdem::PlanarBody b = body(i);
    fdem::half_kick(b, dtf_);
    store(i, b);
  }
}

fdem::PlanarBody FixFdemNveDisc::body(int i) const {
  const double* p = values()[i];
  fdem::PlanarBody b;
  b.x = {atom->x[i][0], atom->x[i][1]};
  b.v = {atom->v[i][0], atom->v[i][1]};
  b.theta = p[1];
  b.omega = atom->omega[i][2];
  b.mass = atom->rmass[i];
  b.inertia = p[0];
  b.force = {atom->f[i][0], atom->f[i][1]};
  b.torque = atom->torque[i][2];
  return b;
}

void FixFdemNveDisc::store(int i, const fdem::PlanarBody& b) {
  atom->x[i][0] = b.x.x();
  atom->x[i][1] = b.x.y();
  atom->v[i][0] = b.v.x();
  atom->v[i][1] = b.v.y();
  values()[i][1] = b.theta;
  atom->omega[i][2] = b.omega;
  atom->f[i][0] = b.force.x();
  atom->f[i][1] = b.force.y();
  atom->torque[i][2] = b.torque;
}

// ---- the bodies as the other styles see them ----

int FixFdemNveDisc::n() const { return atom->nlocal; }
std::int64_t FixFdemNveDisc::n_all() const { return atom->natoms; }
std::int64_t FixFdemNveDisc::body_id(int b) const { return atom->tag[b]; }
double FixFdemNveDisc::mass(int b) const { return atom->rmass[b]; }
double FixFdemNveDisc::inertia_z(int b) const { return values()[b][0]; }
double FixFdemNveDisc::angle(int b) const { return std::remainder(values()[b][1], 2.0 * M_PI); }
Eigen::Vector2d FixFdemNveDisc::centre(int b) const { return {atom->x[b][0], atom->x[b][1]}; }
Eigen::Vector2d FixFdemNveDisc::velocity(int b) const { return {atom->v[b][0], atom->v[b][1]}; }
double FixFdemNveDisc::omega_z(int b) const { return atom->omega[b][2]; }
Eigen::Vector2d FixFdemNveDisc::net_force(int b) const { return {atom->f[b][0], atom->f[b][1]}; }
double FixFdemNveDisc::torque_z(int b) const { return atom->torque[b][2]; }
const int* FixFdemNveDisc::atom_body_ids() const { return atom->tag; }

void FixFdemNveDisc::add_after_final_kick(int b, const Eigen::Vector2d& f, double tz,
                                          double dtf) {
  fdem::PlanarBody s = body(b);
  fdem::add_after_closing_kick(s, f, tz, dtf);
  store(b, s);
}

void FixFdemNveDisc::set_force(int b, const Eigen::Vector2d& f, double tz) {
  atom->f[b][0] = f.x();
  atom->f[b][1] = f.y();
  atom->torque[b][2] = tz;
}

void FixFdemNveDisc::visit_spheres_of_local_bodies(
    const std::function<void(int, const double*)>& visit) const {
  for (int i = 0; i < atom->nlocal; ++i) visit(i, atom->x[i]);
}

// A plain sphere is its own body, on every rank that holds a copy of it.
bool FixFdemNveDisc::label_centres(int nall, std::vector<double>& centre,
                                   std::vector<char>& known, const char*) const {
  double** x = atom->x;
  for (int i = 0; i < nall; ++i) {
    centre[2 * i] = x[i][0];
    centre[2 * i + 1] = x[i][1];
    known[i] = 1;
  }
  return false;
}

// A disc packing: one circle per grain, at the grain's centre of mass, since the sphere
// is the body (a disc's circle sits there up to the outline polygon's round-off). Every
// rank checks the whole packing.
void FixFdemNveDisc::begin_insertion(const fdem::Packing& pk, const std::string& dir) {
  if (const fdem::PackingGrain* g = fdem::first_clump(pk))
    error->all(FLERR, fmt::format("fdem/insert: grain {} of {} has {} circles: plain spheres "
                                  "(fix fdem/nve/disc) need one circle per grain (a D3 = 0 "
                                  "packing); use -var integrator multisphere or auto", g->id, dir,
                                  pk.circles[g->id].size()).c_str());
  for (const fdem::PackingGrain& g : pk.grains) {
    const auto& circles = pk.circles[g.id];
    const double offset = fdem::circle_in_grain_frame(g, circles[0]).norm();
    if (offset > kDiscCentreTolerance * circles[0].r)
      error->all(FLERR, fmt::format("fdem/insert: grain {} of {} (circles.csv line {}): its "
                                    "circle lies {} m from the grain's centroid, where a plain "
                                    "sphere must sit; use -var integrator multisphere", g.id, dir,
                                    circles[0].line, offset).c_str());
  }
}

// The grain's one circle, tag grain id + 1 (the body id), with the grain's mass, polar
// inertia and orientation, in the plane at rest.
void FixFdemNveDisc::insert_grain(const fdem::PackingGrain& g,
                                  const std::vector<fdem::PackingCircle>& circles, bigint,
                                  int type, double density) {
  const int m = fdem::create_sphere(lmp, g.x, g.y, g.id + 1, circles[0].r, g.mass, type, density);
  values()[m][0] = g.inertia;
  values()[m][1] = g.theta;
}

// The property's inertia and orientation kept through the first setup.
void FixFdemNveDisc::end_insertion() { fdem::internals::keep_inserted_values(property()); }
