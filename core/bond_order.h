#pragma once
// Hexatic bond order of the contact network: how much a sample of discs has crystallised.
// Monodisperse-like discs (radii 6–7 mm) consolidated without friction order into
// triangular patches, whose strength is not that of a random packing; |ψ6| says how much
// of the D3 = 0 baseline is crystal (docs/method.md, section 15 "Bond order").
//
// The neighbours of a body are the distinct bodies it touches (a pair touching at several
// points counts once), the bond angle φ_jk that of the branch vector. Per body with at
// least two neighbours, ψ6_j = (1/n_j) Σ_k exp(6 i φ_jk).
//   local  = mean over those bodies of |ψ6_j|: 1 for a triangular lattice, ≈ 1/√n_j for
//            bonds of random direction (0.5 with four neighbours);
//   global = |Σ_j Σ_k exp(6 i φ_jk)| / Σ_j n_j: long-range order, 1 for one crystal,
//            ≈ 0 for a random packing or randomly oriented crystallites.
// Bodies with fewer than two neighbours (rattlers) are left out of both.
#include "core/contact.h"

namespace fdem {

struct BondOrder {
  double local = 0.0;
  double global = 0.0;
  int n_bodies = 0;  // bodies with at least two neighbours
};

BondOrder hexatic_bond_order(const ContactList& contacts);

}  // namespace fdem
