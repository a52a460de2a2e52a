#include "liggghts_plugin/fix_fdem_rigid2d.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/box_servo.h"
#include "liggghts_plugin/grain_spheres.h"
#include "liggghts_plugin/liggghts_internals.h"
#include "liggghts_plugin/style_timer.h"

#include "core/packing_reader.h"
#include "core/periodic.h"
#include "core/strip_order.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include <mpi.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/rigid2d";
constexpr int kPerAtom = 3;  // body id, offset x, y: exchanged and in restart files
enum BodyField { X, Y, THETA, VX, VY, OMEGA, MASS, INERTIA, FX, FY, TORQUE, kBodyFields };
constexpr double kRestartLayout = 2.0e9 + 201;  // "fdem/rigid2d restart, layout 1"
// LIGGGHTS's default interval of its spatial sort of the atoms: the grains move much less
// than their size in as many steps, so the table's order holds that long.
constexpr bigint kOrderEvery = 1000;
}  // namespace

// fix ID group fdem/rigid2d
//
// Why every rank holds every body: a clump's spheres may sit on any rank, and the body
// force is their sum. Replicating a few thousand bodies costs one sum of 3 numbers per
// body and step over the ranks, instead of the per-body bookkeeping of fix multisphere
// and fix rigid/small (which body lives where, which ghosts relay it). The copies stay
// identical because every rank applies the same operations to the same numbers: the sums
// are added up in rank order on every rank, never reduced in a rank-dependent order.
FixFdemRigid2d::FixFdemRigid2d(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 3)
    error->all(FLERR, fmt::format("Illegal {} command: expected 'fix ID group fdem/rigid2d' "
                                  "(no arguments)", kStyle).c_str());
  if (!atom->sphere_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, fmt::format("{} needs atom_style granular (radius, rmass, omega, "
                                  "torque)", kStyle).c_str());
  if (fdem::internals::atoms_have_molecule_ids(lmp))
    error->all(FLERR, fmt::format("{}: the atom style must not have molecule ids (the fix "
                                  "stores each sphere's body there)", kStyle).c_str());
  // Spheres of one body never touch each other: the neighbour lists exclude pairs of the
  // same molecule, and the molecule id of a sphere is its body id (grow_arrays).
  time_integrate = 1;
  create_attribute = 1;
  restart_global = 1;
  restart_peratom = 1;
  comm_forward = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  char* exclude[3] = {const_cast<char*>("exclude"), const_cast<char*>("molecule"), arg[1]};
  neighbor->modify_params(3, exclude);
}

FixFdemRigid2d::~FixFdemRigid2d() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(displace_);
  // body_ is atom->molecule: Atom destroys it.
}

int FixFdemRigid2d::setmask() {
  return INITIAL_INTEGRATE | FINAL_INTEGRATE | PRE_NEIGHBOR;
}

void FixFdemRigid2d::create_bodies(int n) {
  bodies_.assign(n, fdem::PlanarBody{});
  slot_.resize(n);
  for (int b = 0; b < n; ++b) slot_[b] = b;
  sums_.assign(3 * static_cast<std::size_t>(n), 0.0);
  set_owned_range();
}

void FixFdemRigid2d::begin_insertion(const fdem::Packing& pk, const std::string&) {
  create_bodies(static_cast<int>(pk.grains.size()));
  for (const fdem::PackingGrain& g : pk.grains) {
    fdem::PlanarBody& b = body(g.id);
    b.x = {g.x, g.y};
    b.theta = g.theta;
    b.mass = g.mass;
    b.inertia = g.inertia;
  }
}

// One grain owned by this rank: its spheres, each told its body and offset.
void FixFdemRigid2d::insert_grain(const fdem::PackingGrain& g,
                                  const std::vector<fdem::PackingCircle>& circles, bigint tag0,
                                  int type, double density) {
  const int first_local = atom->nlocal;
  const std::vector<fdem::Vec2> d =
      fdem::create_grain_spheres(lmp, g, circles, tag0, type, density);
  for (std::size_t k = 0; k < d.size(); ++k) {
    const int i = first_local + static_cast<int>(k);
    body_[i] = g.id + 1;
    displace_[i][0] = d[k].x();
    displace_[i][1] = d[k].y();
  }
}

void FixFdemRigid2d::end_insertion() { fdem::internals::keep_inserted_values(*this); }

void FixFdemRigid2d::set_owned_range() {
  const int p = comm->nprocs, me = comm->me;
  owned_begin_ = static_cast<int>(static_cast<long long>(n()) * me / p);
  owned_end_ = static_cast<int>(static_cast<long long>(n()) * (me + 1) / p);
}

void FixFdemRigid2d::init() {
  fdem::BodyView(lmp, kStyle);  // the one integrator of the grains
  if (force->newton_pair)
    error->all(FLERR, fmt::format("{} needs 'newton off': each rank sums the forces of its "
                                  "own spheres", kStyle).c_str());
  for (int k = 0; k < n(); ++k)
    if (!(body(k).mass > 0.0) || !(body(k).inertia > 0.0))
      error->all(FLERR, fmt::format("{}: body {} has mass {} and inertia {} (insert the "
                                    "packing with fdem/insert)", kStyle, k + 1, body(k).mass,
                                    body(k).inertia).c_str());
  set_owned_range();
  dtv_ = update->dt;
  dtf_ = 0.5 * update->dt * force->ftm2v;
}

// The run starts from the stored body state: sphere positions and velocities are the
// bodies' already (insertion, restart file), and the forces just computed used them.
void FixFdemRigid2d::setup(int) {
  check_bodies_complete("at the start of the run");
  for (fdem::PlanarBody& b : bodies_) fdem::set_rotation(b);
  sum_forces();
}

// Every rank orders its copy of the table from the same centres, so that the copies, and
// the force sums gathered in table order, stay alike. The records are moved, never
// changed, and each body's arithmetic is the same in any order: the same bits. The
// strips are the neighbour cutoff high, about a grain across.
void FixFdemRigid2d::order_bodies() {
  next_order_ = update->ntimestep + kOrderEvery;
  std::vector<int> order(n());
  if (strip_order_) {
    std::vector<Eigen::Vector2d> centres(n());
    for (int b = 0; b < n(); ++b) centres[b] = body(b).x;
    order = fdem::strip_order(centres, domain->boxlo[1], neighbor->cutneighmax);
  } else {
    for (int b = 0; b < n(); ++b) order[b] = b;
  }
  const std::vector<fdem::PlanarBody> old = bodies_;
  for (int k = 0; k < n(); ++k) {
    bodies_[k] = old[slot_[order[k]]];
    slot_[order[k]] = k;
  }
}

// A sphere of the group outside every body would sit still with nothing to move it.
void FixFdemRigid2d::check_bodies_complete(const char* when) {
  bigint loose_local = 0, loose = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & groupbit) && (body_[i] < 1 || body_[i] > n())) ++loose_local;
  MPI_Allreduce(&loose_local, &loose, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (loose > 0)
    error->all(FLERR, fmt::format("{}: {} spheres {} belong to none of the {} bodies (insert "
                                  "the packing with fdem/insert)", kStyle, loose, when,
                                  n()).c_str());
}

// Ghost spheres need their body id before the neighbour lists are built, which exclude
// pairs of one body: ghosts are new after every exchange. The table is ordered afresh at
// the start of every run, then every kOrderEvery steps.
void FixFdemRigid2d::setup_pre_neighbor() {
  order_bodies();
  comm->forward_comm_fix(this);
  index_atoms();
}

// fix_modify ID order strips|ids: the body table's memory order, strips (the default) or
// by id. Either gives the same bits; ids reads the table at random.
int FixFdemRigid2d::modify_param(int narg, char** arg) {
  if (std::strcmp(arg[0], "order") != 0) return 0;
  if (narg < 2 || (std::strcmp(arg[1], "strips") != 0 && std::strcmp(arg[1], "ids") != 0))
    error->all(FLERR, fmt::format("Illegal fix_modify {} order: expected strips or ids, got '{}'",
                                  id, narg < 2 ? "" : arg[1]).c_str());
  strip_order_ = std::strcmp(arg[1], "strips") == 0;
  next_order_ = 0;
  return 2;
}

void FixFdemRigid2d::pre_neighbor() {
  const fdem::ScopedStyleTime timer(kStyle);
  comm->forward_comm_fix(this);
  if (update->ntimestep >= next_order_) order_bodies();
  index_atoms();
}

// Atoms change places only when they are exchanged, sorted or made ghosts anew, all of
// it just before a neighbour build; the table only here too.
void FixFdemRigid2d::index_atoms() {
  const int nall = atom->nlocal + atom->nghost;
  record_of_atom_.resize(nall);
  // An id out of range is setup's error (check_bodies_complete), after this.
  for (int i = 0; i < nall; ++i)
    record_of_atom_[i] = body_[i] > 0 && body_[i] <= n() ? slot_[body_[i] - 1] : -1;
}

// Velocity Verlet: the opening half kick with the forces of the step before, the drift
// of every body, and the spheres moved with their bodies.
void FixFdemRigid2d::initial_integrate(int) {
  const fdem::ScopedStyleTime timer(kStyle);
  const double lo[2] = {domain->boxlo[0], domain->boxlo[1]};
  const double len[2] = {domain->xprd, domain->yprd};
  for (fdem::PlanarBody& b : bodies_) {
    fdem::half_kick(b, dtf_);
    fdem::drift(b, dtv_);
    // Centres stay in the box, whatever image their spheres are in.
    for (int d = 0; d < 2; ++d)
      if (b.x[d] < lo[d] || b.x[d] >= lo[d] + len[d])
        b.x[d] = lo[d] + fdem::wrap_periodic(b.x[d] - lo[d], len[d]);
    fdem::set_rotation(b);
  }
  set_spheres(true);
}

// The closing half kick with this step's forces, and the sphere velocities of the
// kicked bodies (what the step's outputs and the next force computation start from).
void FixFdemRigid2d::final_integrate() {
  const fdem::ScopedStyleTime timer(kStyle);
  sum_forces();
  for (fdem::PlanarBody& b : bodies_) fdem::half_kick(b, dtf_);
  set_spheres(false);
}

// Each local sphere with its body's velocity at its offset, and with `move` also at its
// body's new position, in the periodic image nearest its old one (LAMMPS wraps atoms
// only when it rebuilds the neighbour lists).
void FixFdemRigid2d::set_spheres(bool move) {
  if (atom->nlocal == 0) return;  // a rank without atoms may have no per-atom arrays yet
  // The fix's arrays in locals: the stores to the atoms' arrays could alias the members,
  // which the loop would otherwise load again for every sphere. The per-atom rows are
  // contiguous (memory->create): one load per value instead of a row pointer and the value.
  double* const x = atom->x[0];
  double* const v = atom->v[0];
  double* const omega = atom->omega[0];
  const double len[2] = {domain->xprd, domain->yprd};
  const int* const record = record_of_atom_.data();
  const double* const displace = displace_[0];
  const fdem::PlanarBody* const bodies = bodies_.data();
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    if (record[i] < 0) continue;
    const fdem::PlanarBody& b = bodies[record[i]];
    const Eigen::Vector2d r = fdem::to_world(b, {displace[2 * i], displace[2 * i + 1]});
    double* const xi = x + 3 * static_cast<std::size_t>(i);
    if (move) {
      xi[0] = fdem::image_nearest(b.x.x() + r.x(), xi[0], len[0]);
      xi[1] = fdem::image_nearest(b.x.y() + r.y(), xi[1], len[1]);
    }
    const Eigen::Vector2d u = fdem::point_velocity(b.v, b.omega, r);
    v[3 * static_cast<std::size_t>(i)] = u.x();
    v[3 * static_cast<std::size_t>(i) + 1] = u.y();
    omega[3 * static_cast<std::size_t>(i) + 2] = b.omega;
  }
}

// F = Σ f_i, T = Σ (R·d_i × f_i + τ_i) over the body's spheres, wherever they are.
void FixFdemRigid2d::sum_forces() {
  std::fill(sums_.begin(), sums_.end(), 0.0);
  // In locals and contiguous rows, as in set_spheres: the stores to the sums could alias
  // the members.
  const int nlocal = atom->nlocal;
  const double* const f = nlocal > 0 ? atom->f[0] : nullptr;
  const double* const torque = nlocal > 0 ? atom->torque[0] : nullptr;
  const int* const record = record_of_atom_.data();
  const double* const displace = nlocal > 0 ? displace_[0] : nullptr;
  const fdem::PlanarBody* const bodies = bodies_.data();
  double* const sums = sums_.data();
  for (int i = 0; i < nlocal; ++i) {
    const int k = record[i];
    if (k < 0) continue;
    const Eigen::Vector2d r = fdem::to_world(bodies[k], {displace[2 * i], displace[2 * i + 1]});
    const double* const fi = f + 3 * static_cast<std::size_t>(i);
    double* s = &sums[3 * static_cast<std::size_t>(k)];
    s[0] += fi[0];
    s[1] += fi[1];
    s[2] += fdem::torque_about_centre(r, {fi[0], fi[1]}) + torque[3 * static_cast<std::size_t>(i) + 2];
  }
  if (comm->nprocs > 1) {
    // Every rank adds the ranks' shares in rank order: every copy gets the same bits, in
    // one collective.
    const int n = static_cast<int>(sums_.size()), p = comm->nprocs;
    gathered_.resize(static_cast<std::size_t>(n) * p);
    MPI_Allgather(sums_.data(), n, MPI_DOUBLE, gathered_.data(), n, MPI_DOUBLE, world);
    for (int j = 0; j < n; ++j) {
      double sum = 0.0;
      for (int r = 0; r < p; ++r) sum += gathered_[static_cast<std::size_t>(r) * n + j];
      sums_[j] = sum;
    }
  }
  for (int k = 0; k < n(); ++k) {
    bodies_[k].force = {sums_[3 * k], sums_[3 * k + 1]};
    bodies_[k].torque = sums_[3 * k + 2];
  }
}

// ---- the bodies as the other styles see them ----

double FixFdemRigid2d::angle(int b) const { return std::remainder(body(b).theta, 2.0 * M_PI); }

void FixFdemRigid2d::add_after_final_kick(int b, const Eigen::Vector2d& f, double tz,
                                          double dtf) {
  fdem::add_after_closing_kick(body(b), f, tz, dtf);
}

void FixFdemRigid2d::set_force(int b, const Eigen::Vector2d& f, double tz) {
  body(b).force = f;
  body(b).torque = tz;
}

// Every rank maps all bodies the same way, so the copies stay identical.
void FixFdemRigid2d::map_centres_affinely(const double lo[2], const double len[2],
                                          const double len_new[2]) {
  for (fdem::PlanarBody& b : bodies_)
    for (int d = 0; d < 2; ++d) b.x[d] = fdem::affine_map(b.x[d], lo[d], len[d], lo[d], len_new[d]);
}

// Between runs, atoms may have come or gone since the last neighbour build (fdem/insert,
// read_restart): then the styles take the calls below, which read the body ids.
fdem::ReplicatedBodies FixFdemRigid2d::replicated() const {
  if (record_of_atom_.size() != static_cast<std::size_t>(atom->nlocal + atom->nghost)) return {};
  return {bodies_.data(), record_of_atom_.data(), atom->nlocal};
}

void FixFdemRigid2d::visit_spheres_of_local_bodies(
    const std::function<void(int, const double*)>& visit) const {
  for (int i = 0; i < atom->nlocal; ++i)
    if (body_[i] > 0) visit(i, body(body_[i] - 1).x.data());
}

// Ghosts know their body since the last neighbour build, and every rank every body.
bool FixFdemRigid2d::label_centres(int nall, std::vector<double>& centre,
                                   std::vector<char>& known, const char*) const {
  for (int i = 0; i < nall; ++i) {
    if (body_[i] < 1) continue;
    const Eigen::Vector2d& c = body(body_[i] - 1).x;
    centre[2 * i] = c.x();
    centre[2 * i + 1] = c.y();
    known[i] = 1;
  }
  return false;
}

// ---- per-atom data: body id (atom->molecule) and offset ----

void FixFdemRigid2d::grow_arrays(int nmax) {
  memory->grow(body_, nmax, "fdem/rigid2d:body");
  memory->grow(displace_, nmax, 2, "fdem/rigid2d:displace");
  fdem::internals::use_as_molecule_ids(lmp, body_);
}

void FixFdemRigid2d::copy_arrays(int i, int j, int) {
  body_[j] = body_[i];
  displace_[j][0] = displace_[i][0];
  displace_[j][1] = displace_[i][1];
}

void FixFdemRigid2d::set_arrays(int i) {
  body_[i] = -1;
  displace_[i][0] = displace_[i][1] = 0.0;
}

int FixFdemRigid2d::pack_exchange(int i, double* buf) {
  buf[0] = body_[i];
  buf[1] = displace_[i][0];
  buf[2] = displace_[i][1];
  return kPerAtom;
}

int FixFdemRigid2d::unpack_exchange(int nlocal, double* buf) {
  body_[nlocal] = static_cast<int>(buf[0]);
  displace_[nlocal][0] = buf[1];
  displace_[nlocal][1] = buf[2];
  return kPerAtom;
}

// LAMMPS's per-atom restart layout: the count of values (itself included) first.
int FixFdemRigid2d::pack_restart(int i, double* buf) {
  buf[0] = kPerAtom + 1;
  pack_exchange(i, buf + 1);
  return kPerAtom + 1;
}

void FixFdemRigid2d::unpack_restart(int nlocal, int nth) {
  double** extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  unpack_exchange(nlocal, &extra[nlocal][m + 1]);
}

int FixFdemRigid2d::size_restart(int) { return kPerAtom + 1; }
int FixFdemRigid2d::maxsize_restart() { return kPerAtom + 1; }

int FixFdemRigid2d::pack_comm(int n, int* list, double* buf, int, int*) {
  for (int k = 0; k < n; ++k) buf[k] = body_[list[k]];
  return 1;
}

void FixFdemRigid2d::unpack_comm(int n, int first, double* buf) {
  for (int k = 0; k < n; ++k) body_[first + k] = static_cast<int>(buf[k]);
}

// ---- the bodies in restart files ----

void FixFdemRigid2d::write_restart(FILE* fp) {
  if (comm->me != 0) return;
  std::vector<double> data(2 + static_cast<std::size_t>(kBodyFields) * n());
  data[0] = kRestartLayout;
  data[1] = n();
  for (int k = 0; k < n(); ++k) {
    double* r = &data[2 + static_cast<std::size_t>(kBodyFields) * k];
    const fdem::PlanarBody& b = body(k);
    r[X] = b.x.x();
    r[Y] = b.x.y();
    r[THETA] = b.theta;
    r[VX] = b.v.x();
    r[VY] = b.v.y();
    r[OMEGA] = b.omega;
    r[MASS] = b.mass;
    r[INERTIA] = b.inertia;
    r[FX] = b.force.x();
    r[FY] = b.force.y();
    r[TORQUE] = b.torque;
  }
  const int size = static_cast<int>(data.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(data.data(), sizeof(double), data.size(), fp);
}

void FixFdemRigid2d::restart(char* buf) {
  const double* data = reinterpret_cast<const double*>(buf);
  if (data[0] != kRestartLayout || !(data[1] >= 0))
    error->all(FLERR, fmt::format("{} {}: the restart file holds fix data of another layout "
                                  "(written by another version of the plugin)", kStyle,
                                  id).c_str());
  create_bodies(static_cast<int>(data[1]));
  for (int k = 0; k < n(); ++k) {
    const double* r = &data[2 + static_cast<std::size_t>(kBodyFields) * k];
    fdem::PlanarBody& b = body(k);
    b.x = {r[X], r[Y]};
    b.theta = r[THETA];
    b.v = {r[VX], r[VY]};
    b.omega = r[OMEGA];
    b.mass = r[MASS];
    b.inertia = r[INERTIA];
    b.force = {r[FX], r[FY]};
    b.torque = r[TORQUE];
  }
}

// Per atom its body id, offset and body record; per body its record, its slot, and its 3
// force sums on this rank and as gathered from every rank.
double FixFdemRigid2d::memory_usage() {
  return atom->nmax * (2 * sizeof(int) + 2 * sizeof(double)) +
         n() * (sizeof(fdem::PlanarBody) + sizeof(int) + 3 * (1 + comm->nprocs) * sizeof(double));
}
