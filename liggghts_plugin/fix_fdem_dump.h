// fix fdem/dump: every N steps writes the per-contact and per-grain dumps
// (core/micro_dump.h) from which fdem_reduce recomputes the micromechanics offline
// (docs/fix_fdem_dump.md).
#ifdef FIX_CLASS

FixStyle(fdem/dump, FixFdemDump)

#else

#ifndef FDEM_FIX_FDEM_DUMP_H
#define FDEM_FIX_FDEM_DUMP_H

#include "fix.h"

#include <memory>
#include <string>

namespace fdem { class ContactGather; }

namespace LAMMPS_NS {

class FixFdemDump : public Fix {
 public:
  FixFdemDump(LAMMPS* lmp, int narg, char** arg);
  ~FixFdemDump() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;

 private:
  void write_dumps();

  std::unique_ptr<fdem::ContactGather> gather_;
  std::string dir_;
  std::string rotation_id_;
  double thickness_ = 0.0;
  bigint last_written_ = -1;
};

}  // namespace LAMMPS_NS

#endif
#endif
