// pair_style gran (liggghts_fdem's): LIGGGHTS's granular pair style, with a lean force
// loop for the one model the project uses, `model hooke/stiffness tangential history`
// (linear spring-dashpot normal force, tangential spring with Coulomb limit and history),
// and `pair_modify fdem_loop packaged|lean` to choose the loop (docs/pair_gran_fdem.md). Why: the
// packaged pair style is a generic template over every LIGGGHTS contact model, and its
// bookkeeping per neighbour pair (the model's data structure filled and cleared for every
// pair, features tested per pair) is most of a step of the clumps. This loop does the
// same arithmetic, operation for operation, so a run gives the same bits as the packaged
// loop (tests/plugin/test_plugin_runs.cpp, PluginContactLoop).
//
// Everything else is LIGGGHTS's own: the style is a PairGranProxy (settings, contact
// history fix, restart data, neighbour lists) under the packaged style's name, which fix
// contacthistory looks the pair style up by. The packaged loop runs for any other model or
// option, and whenever a feature the lean loop does not implement is in use (contact
// reporting to a compute pair/gran/local, stored contact forces, fix rigid masses, ...).
#ifdef PAIR_CLASS

PairStyle(gran, PairGranFdem)

#else

#ifndef FDEM_PAIR_GRAN_FDEM_H
#define FDEM_PAIR_GRAN_FDEM_H

#include "core/hooke_history_contact.h"

#include "pair_gran_proxy.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairGranFdem : public PairGranProxy {
 public:
  explicit PairGranFdem(LAMMPS* lmp);
  void settings(int narg, char** arg) override;
  void modify_params(int narg, char** arg) override;
  void init_style() override;
  void compute_force(int eflag, int vflag, int addflag) override;

 private:
  // The model and no feature the lean loop does not implement (stored contact forces, fix
  // rigid masses, coarse graining, ...): otherwise the packaged loop runs.
  bool lean_loop_applies() const;
  void lean_force_loop(int eflag, int vflag);

  bool lean_model_ = false;      // settings are exactly the model the lean loop implements
  bool packaged_chosen_ = false;  // pair_modify fdem_loop packaged
  bool insert_stream_ = false;   // a fix insert/stream/predefined copies history per pair
  std::string announced_loop_;   // the loop the log last named
  std::vector<int> touching_;    // lean loop: positions of one sphere's touching neighbours
  // Lean loop: how far ahead of a sphere in the atom arrays its neighbours of higher index
  // lie (measure_lead), the distance at which the loop prefetches the spheres' data,
  // measured once per list build (the one at step lead_build_), from leads_.
  int lead_ = 0;
  bigint lead_build_ = -1;
  std::vector<int> leads_;
  void measure_lead();

  // Per type pair (1-based, as LIGGGHTS's property matrices): k_n, k_t (N/m, divided by
  // force->nktv2p as the packaged model does), the
  // damping coefficients (× effective mass) and the friction coefficient, read from the
  // fix property/global values the packaged style reads, at every run (the scripts
  // redefine the friction between stages).
  int ntypes_ = 0;
  std::vector<double> kn_, kt_, gamman_, gammat_, mu_;
  double at(const std::vector<double>& m, int itype, int jtype) const {
    return m[static_cast<std::size_t>(itype) * (ntypes_ + 1) + jtype];
  }
  fdem::HookeHistoryCoefficients coefficients(int itype, int jtype) const {
    return {at(kn_, itype, jtype), at(kt_, itype, jtype), at(gamman_, itype, jtype),
            at(gammat_, itype, jtype), at(mu_, itype, jtype)};
  }
};

}  // namespace LAMMPS_NS

#endif
#endif
