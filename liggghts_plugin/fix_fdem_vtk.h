// fix fdem/vtk: every N steps writes the grains (their packing contours at the bodies'
// poses) and the contact force network as a ParaView series, .vtp files listed by .pvd
// collections whose time is a chosen value, e.g. the axial strain
// (postproc/paraview/paraview_series.h, docs/fix_fdem_vtk.md). Output only: it changes
// no state of the run.
#ifdef FIX_CLASS

FixStyle(fdem/vtk, FixFdemVtk)

#else

#ifndef FDEM_FIX_FDEM_VTK_H
#define FDEM_FIX_FDEM_VTK_H

#include "fix.h"

#include <memory>
#include <string>

namespace fdem {
class ContactGather;
class ParaviewSeries;
struct Packing;
}  // namespace fdem

namespace LAMMPS_NS {

class FixFdemVtk : public Fix {
 public:
  FixFdemVtk(LAMMPS* lmp, int narg, char** arg);
  ~FixFdemVtk() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;

 private:
  void write_frame();

  std::unique_ptr<fdem::ContactGather> gather_;
  std::unique_ptr<fdem::Packing> packing_;
  std::unique_ptr<fdem::ParaviewSeries> series_;  // rank 0 only
  std::string dir_, packing_dir_, rotation_id_;
  std::string time_variable_;  // "" = the step
  int time_slot_ = -1;
  bigint last_written_ = -1;
};

}  // namespace LAMMPS_NS

#endif
#endif
