#include "liggghts_plugin/fdem_integrator.h"

#include "liggghts_plugin/call_core.h"

#include "core/packing_reader.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "variable.h"

#include <fmt/format.h>

#include <cstdio>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;

namespace {
constexpr const char* kCmd = "fdem/integrator";
constexpr const char* kMultisphere = "multisphere";
constexpr const char* kSpheres = "spheres";
constexpr const char* kRigid2d = "rigid2d";
}  // namespace

const fdem::PackingGrain* fdem::first_clump(const Packing& pk) {
  for (const PackingGrain& g : pk.grains)
    if (pk.circles[g.id].size() != 1) return &g;
  return nullptr;
}

// Syntax: fdem/integrator MODE [packing DIR]
//   MODE = auto | rigid2d | multisphere | spheres
// In an empty box (before fdem/insert) the packing DIR decides: auto chooses plain
// spheres when every grain has one circle, planar rigid bodies (rigid2d) otherwise. After read_restart the restart file decides
// (it holds fix multisphere's bodies, or plain spheres) and DIR is not read, so that one
// script serves both (input_scripts/in.fdem_contact_model). An explicit MODE must be
// possible: spheres need one circle per grain, and a restart continues with the
// integrator that wrote it.
void FdemIntegrator::command(int narg, char** arg) {
  if (!(narg == 1 || (narg == 3 && std::strcmp(arg[1], "packing") == 0)))
    error->all(FLERR, fmt::format("Illegal {} command: expected '{} MODE [packing DIR]'", kCmd,
                                  kCmd).c_str());
  const std::string mode = arg[0];
  if (mode != "auto" && mode != kMultisphere && mode != kSpheres && mode != kRigid2d)
    error->all(FLERR, fmt::format("Illegal {} command: integrator '{}' is none of auto, "
                                  "rigid2d, multisphere, spheres", kCmd, mode).c_str());
  std::string chosen;
  if (atom->natoms > 0) {
    // The restart file holds the global data of fix multisphere or fix fdem/rigid2d
    // (their bodies), or neither (plain spheres).
    if (modify->n_restart_data_global_style(kMultisphere) > 0) chosen = kMultisphere;
    else if (modify->n_restart_data_global_style("fdem/rigid2d") > 0) chosen = kRigid2d;
    else chosen = kSpheres;
    if (mode != "auto" && mode != chosen)
      error->all(FLERR, fmt::format("{}: integrator {} given, but the restart file was written "
                                    "by a run with {} (resume with auto or {})", kCmd, mode,
                                    chosen, chosen).c_str());
  } else {
    if (narg != 3)
      error->all(FLERR, fmt::format("{}: the box is empty: 'packing DIR' is needed to choose",
                                    kCmd).c_str());
    const std::string dir = arg[2];
    const fdem::Packing pk = fdem::call_core(lmp, FLERR, fdem::FailingRanks::kAll, kCmd,
                                             [&] { return fdem::read_packing(dir, {false}); });
    const fdem::PackingGrain* clump = fdem::first_clump(pk);
    if (mode == kSpheres && clump)
      error->all(FLERR, fmt::format("{}: integrator spheres needs one circle per grain, but "
                                    "grain {} of {} has {} (use rigid2d, multisphere or auto)", kCmd,
                                    clump->id, dir, pk.circles[clump->id].size()).c_str());
    chosen = mode != "auto" ? mode : (clump ? kRigid2d : kSpheres);
  }
  char* args[3] = {const_cast<char*>(kVariable), const_cast<char*>("string"),
                   const_cast<char*>(chosen.c_str())};
  input->variable->set(3, args);
  if (comm->me == 0) {
    const std::string msg = fmt::format("{}: {} ({} requested)\n", kCmd, chosen, mode);
    if (screen) std::fputs(msg.c_str(), screen);
    if (logfile) std::fputs(msg.c_str(), logfile);
  }
}
