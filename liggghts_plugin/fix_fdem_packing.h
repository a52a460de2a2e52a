// fix fdem/packing: holds the sample's thickness t and grain density ρ as read from the
// packing by fdem/insert, and keeps them in restart files, so that every style that needs
// them takes them from the packing instead of from the input script
// (docs/fix_fdem_packing.md; the rule is liggghts_plugin/sample_values.h).
#ifdef FIX_CLASS

FixStyle(fdem/packing, FixFdemPacking)

#else

#ifndef FDEM_FIX_FDEM_PACKING_H
#define FDEM_FIX_FDEM_PACKING_H

#include "fix.h"

#include <optional>
#include <string>

namespace LAMMPS_NS {

class FixFdemPacking : public Fix {
 public:
  // The ID fdem/insert gives the fix it creates.
  static constexpr const char* kDefaultId = "fdem_packing";

  FixFdemPacking(LAMMPS* lmp, int narg, char** arg);
  int setmask() override { return 0; }
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

  bool has_record() const { return thickness_ > 0.0 && density_ > 0.0; }
  double thickness() const { return thickness_; }
  double density() const { return density_; }
  const std::string& source() const { return source_; }  // where the values came from
  // Sets the values (fdem/insert); error->all if the fix already holds different ones.
  void record(double thickness, double density, const std::string& source);

 private:
  double thickness_ = 0.0;  // m
  double density_ = 0.0;    // kg/m³
  std::string source_;
};

}  // namespace LAMMPS_NS

namespace fdem {

// The run's fix fdem/packing, or nullptr if there is none. After read_restart the script
// must define the fix again with its ID (in.fdem_contact_model does), as for every LAMMPS
// fix with restart data; error->all says so if the data is there and the fix is not.
LAMMPS_NS::FixFdemPacking* find_packing_record(LAMMPS_NS::LAMMPS* lmp);

// fdem/insert: records the packing's values in the run's fix fdem/packing, creating it
// with ID FixFdemPacking::kDefaultId if there is none.
void record_packing(LAMMPS_NS::LAMMPS* lmp, double thickness, double density,
                    const std::string& source);

// The thickness (m) / density (kg/m³) the command `style` uses: `given` if its command
// has the keyword, else the recorded one; error->all (message naming both values) if
// they disagree, or if neither exists (fdem::resolve_sample_value).
double sample_thickness(LAMMPS_NS::LAMMPS* lmp, const char* style, std::optional<double> given);
double sample_density(LAMMPS_NS::LAMMPS* lmp, const char* style, std::optional<double> given);

}  // namespace fdem

#endif
#endif
