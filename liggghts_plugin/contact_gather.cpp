#include "liggghts_plugin/contact_gather.h"

#include "liggghts_plugin/allgather_doubles.h"
#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/liggghts_internals.h"
#include "liggghts_plugin/sphere_body_centres.h"

#include "atom.h"
#include "comm.h"
#include "compute_pair_gran_local.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "lammps.h"
#include "pair_gran.h"
#include "update.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

namespace fdem {

using namespace LAMMPS_NS;

// The pair style reports every touching sphere pair to "its" ComputePairGranLocal through
// the virtual add_pair() while PairGran::compute_pgl() re-runs the force loop (forces are
// not applied, history is not updated). Deriving from that class and overriding add_pair()
// gives us i, j and the force on i directly, with the atom positions as the pair style saw
// them (ghost j = correct periodic image), so no minimum-image guess is needed for the
// normal. The collector is never added to Modify: it is registered with the pair style
// only for the duration of one gather, so a user's own `compute pair/gran/local`
// (the pair style accepts one at a time) keeps working.
class ContactCollector : public ComputePairGranLocal {
 public:
  ContactCollector(LAMMPS* lmp, int& iarg, int narg, char** arg)
      : ComputePairGranLocal(lmp, iarg, narg, arg) {}

  void begin(const int* atom_body_ids, const SphereBodyCentres* centres, ContactList* out) {
    body_ = atom_body_ids;
    centres_ = centres;
    out_ = out;
  }

  void add_pair(int i, int j, double fx, double fy, double, double, double, double, double*,
                const double* const) override {
    const int nlocal = atom->nlocal;
    // newton off: a pair with a ghost j is computed by both owning ranks; keep one.
    if (j >= nlocal && atom->tag[i] <= atom->tag[j]) return;
    const std::int64_t bi = body_[i], bj = body_[j];
    if (bi < 0 || bj < 0 || bi == bj) return;  // loose spheres or intra-body overlaps
    double** x = atom->x;
    const Eigen::Vector2d xi(x[i][0], x[i][1]), xj(x[j][0], x[j][1]);
    const Eigen::Vector2d d = xj - xi;
    const double dist = d.norm();
    Contact c;
    c.body_p = bi;
    c.body_q = bj;
    c.sphere_p = atom->tag[i];
    c.sphere_q = atom->tag[j];
    c.normal = d / dist;
    c.force = -Eigen::Vector2d(fx, fy);  // the pair style reports the force on i (in p)
    // Each sphere lies within its own body, so the sphere→centroid offsets are short and
    // their minimum images are exact; the branch follows the sphere path p→i→j→q.
    const Eigen::Vector2d off_p = min_image(centres_->centre(i) - xi);
    const Eigen::Vector2d off_q = min_image(centres_->centre(j) - xj);
    c.branch = d + off_q - off_p;
    const double overlap = atom->radius[i] + atom->radius[j] - dist;
    c.contact_point = -off_p + c.normal * (atom->radius[i] - 0.5 * overlap);
    out_->push_back(c);
  }

  void pair_finalize() override {}

 private:
  Eigen::Vector2d min_image(Eigen::Vector2d v) const {
    double dz = 0.0;
    domain->minimum_image(v.x(), v.y(), dz);
    return v;
  }

  const int* body_ = nullptr;  // per atom: body id or −1 (GrainBodies::atom_body_ids)
  const SphereBodyCentres* centres_ = nullptr;
  ContactList* out_ = nullptr;
};

namespace {

// Orient a contact so that body_p < body_q (or, within one body pair, sphere_p < sphere_q):
// which sphere the pair style calls i depends on binning and ranks.
void orient_canonically(Contact& c) {
  if (std::tie(c.body_p, c.sphere_p) < std::tie(c.body_q, c.sphere_q)) return;
  std::swap(c.body_p, c.body_q);
  std::swap(c.sphere_p, c.sphere_q);
  c.normal = -c.normal;
  c.force = -c.force;  // force on the new q (old p) from the new p (old q)
  c.contact_point -= c.branch;  // now relative to the old q's centroid
  c.branch = -c.branch;
}

constexpr int kPacked = 12;

void pack(const Contact& c, double* b) {
  const double v[kPacked] = {double(c.body_p), double(c.body_q), double(c.sphere_p),
                             double(c.sphere_q), c.normal.x(), c.normal.y(), c.force.x(),
                             c.force.y(), c.branch.x(), c.branch.y(), c.contact_point.x(),
                             c.contact_point.y()};
  std::copy(v, v + kPacked, b);
}

Contact unpack(const double* b) {
  Contact c;
  c.body_p = static_cast<std::int64_t>(b[0]);
  c.body_q = static_cast<std::int64_t>(b[1]);
  c.sphere_p = static_cast<std::int64_t>(b[2]);
  c.sphere_q = static_cast<std::int64_t>(b[3]);
  c.normal = {b[4], b[5]};
  c.force = {b[6], b[7]};
  c.branch = {b[8], b[9]};
  c.contact_point = {b[10], b[11]};
  return c;
}

}  // namespace

void sort_contacts_canonically(ContactList& contacts) {
  std::sort(contacts.begin(), contacts.end(), [](const Contact& a, const Contact& b) {
    return std::tie(a.body_p, a.body_q, a.sphere_p, a.sphere_q) <
           std::tie(b.body_p, b.body_q, b.sphere_p, b.sphere_q);
  });
}

ContactGather::ContactGather(LAMMPS* lmp, const char* caller)
    : lmp_(lmp), caller_(caller), centres_(std::make_unique<SphereBodyCentres>(lmp, caller)) {
  const char* args[] = {"fdem_contact_gather", "all", "fdem/contact_gather", "id"};
  int iarg = 3;
  // Created after the first run too (a compute defined between runs): see
  // liggghts_internals.h for why the construction must see step 0.
  internals::run_as_at_step_zero(
      lmp, [&] { collector_ = new ContactCollector(lmp, iarg, 4, const_cast<char**>(args)); });
}

ContactGather::~ContactGather() { delete collector_; }

ContactList ContactGather::local_contacts() {
  auto* pair = static_cast<PairGran*>(lmp_->force->pair_match("gran", 0));
  if (!pair)
    lmp_->error->all(FLERR, (std::string(caller_) + " needs a granular pair style").c_str());
  const BodyView bodies(lmp_, caller_);
  // fix fdem/biaxial moves the spheres at the end of a step without refreshing their
  // ghosts unless LAMMPS writes output: refresh them here so that contacts across
  // sub-domain and periodic boundaries are measured on the current positions.
  lmp_->comm->forward_comm();
  centres_->update(true);

  ContactList out;
  ComputePairGranLocal* users = pair->cpl();
  int dnum = 0;
  if (users) pair->unregister_compute_pair_local(users);
  pair->register_compute_pair_local(collector_, dnum);
  collector_->begin(bodies->atom_body_ids(), centres_.get(), &out);
  pair->compute_pgl(0, 0);
  pair->unregister_compute_pair_local(collector_);
  if (users) pair->register_compute_pair_local(users, dnum);

  for (Contact& c : out) orient_canonically(c);
  return out;
}

ContactList ContactGather::all_contacts() {
  const ContactList mine = local_contacts();
  std::vector<double> send(mine.size() * kPacked);
  for (std::size_t k = 0; k < mine.size(); ++k) pack(mine[k], &send[k * kPacked]);
  const std::vector<double> recv = allgather_doubles(send, lmp_->world);
  ContactList all(recv.size() / kPacked);
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = unpack(&recv[k * kPacked]);
  sort_contacts_canonically(all);
  return all;
}

}  // namespace fdem
