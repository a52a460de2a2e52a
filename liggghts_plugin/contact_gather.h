#pragma once
// ContactGather: THE place where sphere–sphere contacts between different bodies
// (multisphere clumps or plain spheres, body_access.h) are taken from LIGGGHTS into an
// fdem::ContactList (core/contact.h).
//
// For the micromechanics computes (fabric, anisotropy, blocking moment, rotation) and any other
// style: this header is stable. Typical use inside a compute:
//     fdem::ContactGather gather(lmp, "compute fdem/fabric");   // in the constructor
//     fdem::ContactList all = gather.all_contacts();            // in compute_vector()
// Each Contact holds (see core/contact.h):
//   body_p < body_q            body ids (= packing grain id + 1)
//   sphere_p, sphere_q         atom tags (fdem/insert numbers them in grain order, so they
//                              are the same on any number of ranks)
//   normal                     unit vector from sphere p's centre to sphere q's centre
//   force                      total (normal + tangential) force on q exerted by p
//   branch                     xcm(q) − xcm(p), minimum image
//   contact_point              middle of the overlap, relative to xcm(p)
// Both calls are collective (every rank must call them at the same point, e.g. from a
// compute invoked on the same step) and re-run the pair style's force loop without
// applying forces or updating contact history (PairGran::compute_pgl), so call them every
// N steps, not every step.
#include "core/contact.h"

#include <memory>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace fdem {

class ContactCollector;  // internal: the hook into the pair style (contact_gather.cpp)
class SphereBodyCentres;

class ContactGather {
 public:
  // `caller` names the style in error messages. Needs a granular pair style and exactly
  // one integrator of the grains (body_access.h) when a gather is requested (not at
  // construction).
  ContactGather(LAMMPS_NS::LAMMPS* lmp, const char* caller);
  ~ContactGather();
  ContactGather(const ContactGather&) = delete;
  ContactGather& operator=(const ContactGather&) = delete;

  // Contacts computed by this rank; over all ranks each contact appears exactly once.
  // Oriented canonically (body_p < body_q), in the pair style's order: for reductions
  // that are summed over the ranks afterwards.
  ContactList local_contacts();

  // Every contact of the run on every rank, sorted canonically, so any reduction over
  // it is independent of the number of ranks.
  ContactList all_contacts();

 private:
  LAMMPS_NS::LAMMPS* lmp_;
  const char* caller_;
  ContactCollector* collector_ = nullptr;
  std::unique_ptr<SphereBodyCentres> centres_;  // body centre of every sphere (branches)
};

// Canonical order used by both calls.
void sort_contacts_canonically(ContactList& contacts);

}  // namespace fdem
