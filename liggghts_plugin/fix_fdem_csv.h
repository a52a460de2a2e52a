// fix fdem/csv: writes named values (step, time, equal-style variables, compute and fix
// scalars/vector entries) as the columns of a CSV file every N steps
// (docs/fix_fdem_csv.md). Adding a column to a study output is one more NAME VALUE pair.
#ifdef FIX_CLASS

FixStyle(fdem/csv, FixFdemCsv)

#else

#ifndef FDEM_FIX_FDEM_CSV_H
#define FDEM_FIX_FDEM_CSV_H

#include "fix.h"

#include <cstdio>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixFdemCsv : public Fix {
 public:
  FixFdemCsv(LAMMPS* lmp, int narg, char** arg);
  ~FixFdemCsv() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;

 private:
  enum class Source { STEP, TIME, VARIABLE, COMPUTE, FIX };
  struct Column {
    std::string name;
    std::string text;  // as given, for messages
    Source source = Source::STEP;
    std::string id;    // variable, compute or fix id
    int index = 0;     // 0: scalar, k ≥ 1: vector entry k
    int slot = -1;     // variable/compute/fix index, resolved in init()
  };
  double value(Column& c);
  void write_row();

  std::vector<Column> columns_;
  std::string path_;
  FILE* fp_ = nullptr;
  bigint last_written_ = -1;
};

}  // namespace LAMMPS_NS

#endif
#endif
