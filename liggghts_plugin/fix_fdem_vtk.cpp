#include "liggghts_plugin/fix_fdem_vtk.h"
#include "liggghts_plugin/style_timer.h"

#include "liggghts_plugin/body_access.h"
#include "liggghts_plugin/call_core.h"
#include "liggghts_plugin/contact_gather.h"
#include "liggghts_plugin/fix_fdem_packing.h"
#include "liggghts_plugin/fix_fdem_rotation.h"
#include "liggghts_plugin/sample_values.h"

#include "core/packing_reader.h"
#include "postproc/paraview/paraview_series.h"

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/vtk";
constexpr const char* kUsage = "N DIR packing PACKING_DIR rotation FIX_ID [time v_NAME]";
}  // namespace

// fix ID group fdem/vtk N DIR packing PACKING_DIR rotation FIX_ID [time v_NAME]
FixFdemVtk::FixFdemVtk(LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg), gather_(new fdem::ContactGather(lmp, kStyle)) {
  if (narg < 5)
    error->all(FLERR, fmt::format("Illegal {} command: expected '{}'", kStyle, kUsage).c_str());
  nevery = force->inumeric(FLERR, arg[3]);
  if (nevery < 1)
    error->all(FLERR, fmt::format("Illegal {} command: N = {} must be >= 1", kStyle, arg[3])
                          .c_str());
  dir_ = arg[4];
  for (int i = 5; i < narg; i += 2) {
    if (i + 1 >= narg)
      error->all(FLERR, fmt::format("Illegal {} command: '{}' needs a value (expected '{}')",
                                    kStyle, arg[i], kUsage).c_str());
    const std::string key = arg[i], value = arg[i + 1];
    if (key == "packing") {
      packing_dir_ = value;
    } else if (key == "rotation") {
      rotation_id_ = value;
    } else if (key == "time") {
      if (value.rfind("v_", 0) != 0 || value.size() < 3)
        error->all(FLERR, fmt::format("Illegal {} command: time '{}' is not v_NAME of an "
                                      "equal-style variable", kStyle, value).c_str());
      time_variable_ = value.substr(2);
    } else {
      error->all(FLERR, fmt::format("Illegal {} command: unknown keyword '{}' (expected '{}')",
                                    kStyle, key, kUsage).c_str());
    }
  }
  if (packing_dir_.empty() || rotation_id_.empty())
    error->all(FLERR, fmt::format("Illegal {} command: 'packing' and 'rotation' are required "
                                  "(expected '{}')", kStyle, kUsage).c_str());
  // The contours are the packing folder's: a restart file holds none, so a resumed run
  // names the folder too (in.biaxial_resume: -var packing DIR).
  if (packing_dir_ == "none")
    error->all(FLERR, fmt::format("{}: packing none: the series draws the grains' contours of "
                                  "the packing folder (contours.csv); give it (in.biaxial_resume: "
                                  "-var packing DIR)", kStyle).c_str());
  // Every rank reads the folder, so that a bad one is refused by all of them alike.
  packing_ = fdem::call_core(lmp, FLERR, fdem::FailingRanks::kAll, kStyle, [&] {
    return std::make_unique<fdem::Packing>(fdem::read_packing(packing_dir_));
  });
  if (packing_->contours.size() != packing_->grains.size())
    error->all(FLERR, fmt::format("{}: packing {} has no contours.csv (the grains' outlines)",
                                  kStyle, packing_dir_).c_str());
  if (comm->me == 0)
    series_ = fdem::call_core(lmp, FLERR, fdem::FailingRanks::kOne, kStyle,
                              [&] { return std::make_unique<fdem::ParaviewSeries>(dir_); });
}

FixFdemVtk::~FixFdemVtk() = default;

int FixFdemVtk::setmask() { return END_OF_STEP; }

void FixFdemVtk::init() {
  find_fix_fdem_rotation(lmp, rotation_id_.c_str(), kStyle);
  if (!time_variable_.empty()) {
    time_slot_ = input->variable->find(const_cast<char*>(time_variable_.c_str()));
    if (time_slot_ < 0 || !input->variable->equalstyle(time_slot_))
      error->all(FLERR, fmt::format("{}: time: '{}' is not an equal-style variable", kStyle,
                                    time_variable_).c_str());
  }
  // The packing must be the run's: as many grains as bodies, the sample's thickness.
  const std::int64_t bodies = fdem::BodyView(lmp, kStyle)->n_all();
  if (bodies != static_cast<std::int64_t>(packing_->grains.size()))
    error->all(FLERR, fmt::format("{}: packing {} has {} grains, the run {} bodies: not the "
                                  "packing of this run", kStyle, packing_dir_,
                                  packing_->grains.size(), bodies).c_str());
  if (const FixFdemPacking* record = fdem::find_packing_record(lmp);
      record && record->has_record() &&
      std::fabs(record->thickness() - packing_->thickness) >
          fdem::kSampleValueTolerance * std::max(record->thickness(), packing_->thickness))
    error->all(FLERR, fmt::format("{}: packing {} has thickness {}, the run's sample {} ({}): "
                                  "not the packing of this run", kStyle, packing_dir_,
                                  packing_->thickness, record->thickness(),
                                  record->source()).c_str());
}

// The state a run starts from is a frame too (ε_a = 0 at the start of shear), once.
void FixFdemVtk::setup(int) {
  if (update->ntimestep % nevery == 0) write_frame();
}

void FixFdemVtk::end_of_step() {
  const fdem::ScopedStyleTime timer(kStyle);
  write_frame();
}

// The state a run ends in is a frame too, as fix fdem/csv's last row.
void FixFdemVtk::post_run() { write_frame(); }

void FixFdemVtk::write_frame() {
  if (last_written_ == update->ntimestep) return;
  last_written_ = update->ntimestep;
  // Collective: every rank evaluates the time and gathers the bodies and contacts.
  double time = static_cast<double>(update->ntimestep);
  if (time_slot_ >= 0) {
    modify->clearstep_compute();
    time = input->variable->compute_equal(time_slot_);
    modify->addstep_compute(update->ntimestep + nevery);
  }
  const fdem::ContactList contacts = gather_->all_contacts();
  const fdem::BodyTable bodies = fdem::all_bodies(lmp, kStyle);
  if (comm->me != 0) return;
  // The rotations at this step without updating fix fdem/rotation: a sample at a step it
  // would not have taken changes the round-off of its sums (shear.csv's rotation columns).
  const fdem::RotationTracker& rotation =
      find_fix_fdem_rotation(lmp, rotation_id_.c_str(), kStyle).tracker();
  fdem::SeriesFrame frame;
  frame.step = update->ntimestep;
  frame.time = time;
  frame.cell_origin = {domain->boxlo[0], domain->boxlo[1]};
  frame.cell_size = {domain->xprd, domain->yprd};
  frame.thickness = packing_->thickness;
  frame.grains.reserve(bodies.bodies().size());
  for (const fdem::BodyState& b : bodies.bodies())
    frame.grains.push_back({b.id, b.xcm, b.angle, rotation.accumulated_at(b.id, b.angle), b.vcm,
                            b.omega_z});
  frame.contacts = contacts;
  fdem::call_core(lmp, FLERR, fdem::FailingRanks::kOne, kStyle,
                  [&] { series_->write(*packing_, frame); });
}
