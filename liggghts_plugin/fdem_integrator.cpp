#include "liggghts_plugin/fdem_integrator.h"

#include "liggghts_plugin/call_core.h"
#include "liggghts_plugin/grain_integrators.h"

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
}  // namespace

const fdem::PackingGrain* fdem::first_clump(const Packing& pk) {
  for (const PackingGrain& g : pk.grains)
    if (pk.circles[g.id].size() != 1) return &g;
  return nullptr;
}

// Syntax: fdem/integrator MODE [packing DIR]
//   MODE = auto or an integrator of grain_integrators() (discs, rigid2d, multisphere; the
//   old spelling spheres for discs)
// In an empty box (before fdem/insert) the packing DIR decides: auto chooses the first
// integrator of the table that can run it, plain spheres (discs) when every grain has one
// circle, planar rigid bodies (rigid2d) otherwise. After read_restart the restart file
// decides (it holds the bodies of fix fdem/rigid2d or fix multisphere, or plain spheres)
// and DIR is not read, so that one script serves both (input_scripts/in.fdem_contact_model).
// An explicit MODE must be possible: discs need one circle per grain, and a restart
// continues with the integrator that wrote it.
void FdemIntegrator::command(int narg, char** arg) {
  using fdem::GrainIntegrator;
  if (!(narg == 1 || (narg == 3 && std::strcmp(arg[1], "packing") == 0)))
    error->all(FLERR, fmt::format("Illegal {} command: expected '{} MODE [packing DIR]'", kCmd,
                                  kCmd).c_str());
  const std::string mode = arg[0];
  const GrainIntegrator* requested = fdem::find_grain_integrator(mode);
  if (mode != "auto" && !requested)
    error->all(FLERR, fmt::format("Illegal {} command: integrator '{}' is none of auto, {}",
                                  kCmd, mode, fdem::grain_integrator_names()).c_str());
  const GrainIntegrator* chosen = nullptr;
  if (atom->natoms > 0) {
    // The restart file holds the global data of the fix whose bodies it keeps, or none
    // (plain spheres).
    for (const GrainIntegrator& g : fdem::grain_integrators())
      if (!chosen && g.bodies_in_restart && modify->n_restart_data_global_style(g.fix_style) > 0)
        chosen = &g;
    for (const GrainIntegrator& g : fdem::grain_integrators())
      if (!chosen && !g.bodies_in_restart) chosen = &g;
    if (requested && requested != chosen)
      error->all(FLERR, fmt::format("{}: integrator {} given, but the restart file was written "
                                    "by a run with {} (resume with auto or {})", kCmd, mode,
                                    chosen->name, chosen->name).c_str());
  } else {
    if (narg != 3)
      error->all(FLERR, fmt::format("{}: the box is empty: 'packing DIR' is needed to choose",
                                    kCmd).c_str());
    const std::string dir = arg[2];
    const fdem::Packing pk = fdem::call_core(lmp, FLERR, fdem::FailingRanks::kAll, kCmd,
                                             [&] { return fdem::read_packing(dir, {false}); });
    const fdem::PackingGrain* clump = fdem::first_clump(pk);
    if (requested && requested->one_circle_per_grain && clump)
      error->all(FLERR, fmt::format("{}: integrator {} needs one circle per grain, but "
                                    "grain {} of {} has {} (use rigid2d, multisphere or auto)", kCmd,
                                    mode, clump->id, dir, pk.circles[clump->id].size()).c_str());
    for (const GrainIntegrator& g : fdem::grain_integrators())
      if (!chosen && (!g.one_circle_per_grain || !clump)) chosen = &g;
    if (requested) chosen = requested;
  }
  char* args[3] = {const_cast<char*>(kVariable), const_cast<char*>("string"),
                   const_cast<char*>(chosen->name)};
  input->variable->set(3, args);
  if (comm->me == 0) {
    const std::string msg = fmt::format("{}: {} ({} requested)\n", kCmd, chosen->name, mode);
    if (screen) std::fputs(msg.c_str(), screen);
    if (logfile) std::fputs(msg.c_str(), logfile);
  }
}
