#include "liggghts_plugin/sphere_body_centres.h"

#include "liggghts_plugin/body_access.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"

#include <fmt/format.h>

namespace fdem {

using namespace LAMMPS_NS;

constexpr int kForward = SphereBodyCentres::kForward;
constexpr int kReverse = SphereBodyCentres::kReverse;

// LAMMPS moves per-atom data between neighbour ranks only through a Fix's pack/unpack
// hooks. This Fix is never added to Modify (like ContactGather's collector): it only lends
// its hooks to comm->forward_comm_fix / reverse_comm_fix. Those use the buffers sized for
// the registered fixes: the integrator that asks for the communication checks that its fix
// communicates as many values per atom (GrainBodies::label_centres).
class SphereBodyCentreComm : public Fix {
 public:
  SphereBodyCentreComm(LAMMPS* lmp, SphereBodyCentres* owner)
      : Fix(lmp, 3, const_cast<char**>(kArgs)), owner_(owner) {
    comm_forward = kForward;
    comm_reverse = kReverse;
  }
  int setmask() override { return 0; }

  // Ghost → owner. A copy that knows the centre passes it on; swaps are unpacked in
  // reverse order, so a ghost of a ghost always delivers before the ghost relays it.
  int pack_reverse_comm(int n, int first, double* buf) override {
    for (int i = first, m = 0; i < first + n; ++i) {
      buf[m++] = owner_->known_[i];
      buf[m++] = owner_->centre_[2 * i];
      buf[m++] = owner_->centre_[2 * i + 1];
    }
    return kReverse;
  }
  void unpack_reverse_comm(int n, int* list, double* buf) override {
    for (int k = 0, m = 0; k < n; ++k, m += kReverse) {
      const int j = list[k];
      if (buf[m] == 0.0 || owner_->known_[j]) continue;
      owner_->known_[j] = 1;
      owner_->centre_[2 * j] = buf[m + 1];
      owner_->centre_[2 * j + 1] = buf[m + 2];
    }
  }

  // Owner → ghosts (a periodic image has the same body, so the same centre).
  int pack_comm(int n, int* list, double* buf, int, int*) override {
    for (int k = 0, m = 0; k < n; ++k) {
      buf[m++] = owner_->centre_[2 * list[k]];
      buf[m++] = owner_->centre_[2 * list[k] + 1];
    }
    return kForward;
  }
  void unpack_comm(int n, int first, double* buf) override {
    for (int i = first, m = 0; i < first + n; ++i) {
      owner_->centre_[2 * i] = buf[m++];
      owner_->centre_[2 * i + 1] = buf[m++];
      owner_->known_[i] = 1;
    }
  }

 private:
  static constexpr const char* kArgs[3] = {"fdem_sphere_body_centres", "all", "fdem/sphere_body_centres"};
  SphereBodyCentres* owner_;
};

SphereBodyCentres::SphereBodyCentres(LAMMPS* lmp, const char* caller)
    : lmp_(lmp), caller_(caller), comm_(std::make_unique<SphereBodyCentreComm>(lmp, this)) {}

SphereBodyCentres::~SphereBodyCentres() = default;

void SphereBodyCentres::update(bool with_ghosts) {
  const BodyView view(lmp_, caller_);
  const GrainBodies& bodies = *view;
  replicated_ = bodies.replicated();
  // Every rank holds every body; ghosts know their body since the last neighbour build.
  if (replicated_) return;
  const int nlocal = lmp_->atom->nlocal, nall = nlocal + lmp_->atom->nghost;
  centre_.assign(2 * nall, 0.0);
  known_.assign(nall, 0);
  if (!bodies.label_centres(nall, centre_, known_, caller_)) return;
  // On one rank every body is local, so every copy is labelled already.
  const bool one_rank = lmp_->comm->nprocs == 1;
  if (!one_rank) lmp_->comm->reverse_comm_fix(comm_.get());
  const int* body = bodies.atom_body_ids();
  double** x = lmp_->atom->x;
  for (int i = 0; i < nlocal; ++i) {
    if (body[i] >= 0 && !known_[i])
      lmp_->error->one(FLERR, fmt::format("{}: sphere {} at ({:.9g}, {:.9g}) belongs to body {}, "
                                          "which no rank owns (a lost multisphere body); box "
                                          "x [{:.9g}, {:.9g}) y [{:.9g}, {:.9g})",
                                          caller_, lmp_->atom->tag[i], x[i][0], x[i][1], body[i],
                                          lmp_->domain->boxlo[0], lmp_->domain->boxhi[0],
                                          lmp_->domain->boxlo[1], lmp_->domain->boxhi[1])
                                  .c_str());
  }
  if (with_ghosts && !one_rank) lmp_->comm->forward_comm_fix(comm_.get());
}

}  // namespace fdem
