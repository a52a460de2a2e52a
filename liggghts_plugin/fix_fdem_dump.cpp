#include "liggghts_plugin/fix_fdem_dump.h"
#include "liggghts_plugin/style_timer.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/call_core.h"
#include "liggghts_plugin/contact_gather.h"
#include "liggghts_plugin/fix_fdem_packing.h"
#include "liggghts_plugin/micro_style_args.h"
#include "liggghts_plugin/fix_fdem_rotation.h"

#include "core/micro_dump.h"

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "update.h"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/dump";
}

// fix ID group fdem/dump N DIR rotation FIX_ID [thickness T]  (default: the packing's)
FixFdemDump::FixFdemDump(LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg), gather_(new fdem::ContactGather(lmp, kStyle)) {
  if (narg < 5)
    error->all(FLERR, fmt::format("Illegal {} command: expected 'N DIR rotation FIX_ID "
                                  "[thickness T]'", kStyle).c_str());
  nevery = force->inumeric(FLERR, arg[3]);
  if (nevery < 1)
    error->all(FLERR, fmt::format("Illegal {} command: N = {} must be >= 1", kStyle, arg[3])
                          .c_str());
  dir_ = arg[4];
  const fdem::MicroStyleArgs args =
      fdem::parse_micro_style_args(error, force, kStyle, 5, narg, arg);
  rotation_id_ = args.rotation_id;
  thickness_ = fdem::sample_thickness(lmp, kStyle, args.thickness);
  if (comm->me == 0) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec)
      error->one(FLERR, fmt::format("{}: cannot create directory '{}': {}", kStyle, dir_,
                                    ec.message()).c_str());
  }
}

FixFdemDump::~FixFdemDump() = default;

int FixFdemDump::setmask() { return END_OF_STEP; }

void FixFdemDump::init() { find_fix_fdem_rotation(lmp, rotation_id_.c_str(), kStyle); }

void FixFdemDump::setup(int) {
  if (update->ntimestep % nevery == 0) write_dumps();
}

void FixFdemDump::end_of_step() {
  const fdem::ScopedStyleTime timer(kStyle);
  write_dumps();
}

void FixFdemDump::write_dumps() {
  if (last_written_ == update->ntimestep) return;
  last_written_ = update->ntimestep;
  FixFdemRotation& rotation = find_fix_fdem_rotation(lmp, rotation_id_.c_str(), kStyle);
  rotation.update_now();
  const fdem::ContactList contacts = gather_->all_contacts();
  const fdem::BodyTable bodies = fdem::all_bodies(lmp, kStyle);
  if (comm->me != 0) return;
  const fdem::CellHeader cell{update->ntimestep, domain->xprd, domain->yprd, thickness_};
  fdem::GrainDump grains{cell, {}};
  grains.grains.reserve(bodies.bodies().size());
  for (const fdem::BodyState& b : bodies.bodies())
    grains.grains.push_back({b.id, b.xcm.x(), b.xcm.y(), b.angle,
                             rotation.tracker().accumulated(b.id)});
  const std::filesystem::path dir(dir_);
  fdem::call_core(lmp, FLERR, fdem::FailingRanks::kOne, kStyle, [&] {
    fdem::write_contact_dump((dir / fdem::contact_dump_name(cell.step)).string(),
                             {cell, contacts});
    fdem::write_grain_dump((dir / fdem::grain_dump_name(cell.step)).string(), grains);
  });
}
