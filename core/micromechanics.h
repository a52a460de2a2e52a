#pragma once
// Every micromechanical quantity of one state, from one contact list and the per-body
// data. The plugin's compute fdem/micro and the offline reducer fdem_reduce both call
// compute_micromechanics(), so "in-run equals offline" tests only their glue.
#include "core/blocking_moment.h"
#include "core/bond_order.h"
#include "core/contact.h"
#include "core/contact_statistics.h"
#include "core/fabric.h"
#include "core/force_anisotropy.h"
#include "core/love_weber_stress.h"
#include <cstdint>
#include <string>
#include <vector>

namespace fdem {

struct BodyRotation {
  std::int64_t id = -1;
  double rotation = 0.0;  // accumulated Δθ since the start of shear (rad)
};

struct Micromechanics {
  ContactStatistics contacts;
  Anisotropy fabric;
  ForceAnisotropy forces;
  Eigen::Matrix2d stress = Eigen::Matrix2d::Zero();  // Love–Weber, compression positive
  StressInvariants invariants;
  double q_over_p = 0.0;      // measured, 0 when p = 0
  double sff_q_over_p = 0.0;  // ½(a_c + a_n + a_t)
  BlockingMoment blocking;
  BondOrder bond_order;
  double rotation_mobility = 0.0;
  std::vector<std::int64_t> body_ids;  // ascending; the slot order of the per-body vectors
  std::vector<double> body_rotation;
};

// `bodies` lists every body of the sample (N_p), in any order. The contacts should be
// in a canonical order (e.g. sorted by body and sphere ids) so that sums, hence results,
// are bit-identical however the contacts were gathered. area = Lx·Ly, thickness t.
Micromechanics compute_micromechanics(const ContactList& contacts,
                                      const std::vector<BodyRotation>& bodies, double area,
                                      double thickness);

// The global columns in their fixed output order. The first eleven are the shear CSV
// columns of the issue; more may be appended, never reordered.
const std::vector<std::string>& micromechanics_columns();
std::vector<double> micromechanics_values(const Micromechanics& m);

}  // namespace fdem
