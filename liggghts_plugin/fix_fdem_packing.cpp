#include "liggghts_plugin/fix_fdem_packing.h"

#include "liggghts_plugin/call_core.h"
#include "liggghts_plugin/sample_values.h"

#include "core/packing_reader.h"

#include "comm.h"
#include "error.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

namespace {
constexpr const char* kStyle = "fix fdem/packing";
// Layout of this fix's restart data: version, thickness, density.
constexpr double kLayoutVersion = 1.0;
constexpr int kRestartValues = 3;
}  // namespace

// fix ID group fdem/packing [thickness T density RHO | packing DIR]
// Without values the fix is empty until fdem/insert or a restart file fills it.
FixFdemPacking::FixFdemPacking(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  double t = 0.0, rho = 0.0;
  std::string packing;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      error->all(FLERR, fmt::format("Illegal {} command: '{}' needs a value", kStyle,
                                    arg[iarg]).c_str());
    if (!std::strcmp(arg[iarg], "thickness")) t = force->numeric(FLERR, arg[iarg + 1]);
    else if (!std::strcmp(arg[iarg], "density")) rho = force->numeric(FLERR, arg[iarg + 1]);
    else if (!std::strcmp(arg[iarg], "packing")) packing = arg[iarg + 1];
    else
      error->all(FLERR, fmt::format("Illegal {} command: unknown keyword '{}'", kStyle,
                                    arg[iarg]).c_str());
  }
  if (packing == "none" && narg == 5) {
    // "packing none": no folder given (input_scripts/in.biaxial_resume's default).
  } else if (!packing.empty()) {
    if (narg != 5)
      error->all(FLERR, fmt::format("Illegal {} command: 'packing DIR' comes alone (the "
                                    "thickness and density are the packing's)", kStyle).c_str());
    fdem::call_core(lmp, FLERR, fdem::FailingRanks::kAll, kStyle, [&] {
      const fdem::PackingSample sample = fdem::read_packing_sample(packing);
      record(sample.thickness, sample.density, packing + "/packing.json");
    });
  } else if (narg > 3) {
    if (!(t > 0.0) || !(rho > 0.0))
      error->all(FLERR, fmt::format("Illegal {} command: give both 'thickness T' and "
                                    "'density RHO', each > 0", kStyle).c_str());
    record(t, rho, fmt::format("fix {} {}", id, style));
  }
  restart_global = 1;
}

void FixFdemPacking::record(double thickness, double density, const std::string& source) {
  if (!(thickness > 0.0) || !(density > 0.0) || !std::isfinite(thickness) ||
      !std::isfinite(density))
    error->all(FLERR, fmt::format("{} {}: thickness {} and density {} must be > 0", kStyle, id,
                                  thickness, density).c_str());
  if (has_record()) {
    const auto differs = [](double a, double b) {
      return std::fabs(a - b) > fdem::kSampleValueTolerance * std::max(std::fabs(a), std::fabs(b));
    };
    if (differs(thickness, thickness_) || differs(density, density_))
      error->all(FLERR, fmt::format("{} {}: {} gives thickness {} and density {}, but the "
                                    "sample already has thickness {} and density {} ({})",
                                    kStyle, id, source, thickness, density, thickness_,
                                    density_, source_).c_str());
  }
  thickness_ = thickness;
  density_ = density;
  source_ = source;
}

void FixFdemPacking::write_restart(FILE* fp) {
  const double data[kRestartValues] = {kLayoutVersion, thickness_, density_};
  if (comm->me == 0) {
    int size = sizeof(data);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(data, sizeof(data), 1, fp);
  }
}

void FixFdemPacking::restart(char* buf) {
  const double* data = reinterpret_cast<const double*>(buf);
  if (data[0] != kLayoutVersion)
    error->all(FLERR, fmt::format("{} {}: restart data of layout {} (expected {})", kStyle, id,
                                  data[0], kLayoutVersion).c_str());
  // A fix without a record wrote zeros; a record the command gave (packing DIR) must
  // agree with the file's.
  if (data[1] == 0.0 && data[2] == 0.0) return;
  record(data[1], data[2], "the restart file");
}

namespace fdem {

FixFdemPacking* find_packing_record(LAMMPS* lmp) {
  Modify* modify = lmp->modify;
  if (Fix* f = modify->find_fix_style_strict("fdem/packing", 0))
    return static_cast<FixFdemPacking*>(f);
  // Restart data of a fix fdem/packing that no command has re-created: as for every LAMMPS
  // fix, the script must define it (in.fdem_contact_model does). It is not created here,
  // because this is called from other styles' constructors, and a fix created while
  // another fix is being constructed would take its slot in Modify's list.
  if (modify->n_restart_data_global_style("fdem/packing") > 0)
    lmp->error->all(FLERR, fmt::format("the restart file holds the sample record of fix "
                                       "fdem/packing '{}': define 'fix {} all fdem/packing' "
                                       "after read_restart (input_scripts/in.fdem_contact_model "
                                       "does)", modify->id_restart_data_global_style("fdem/packing", 0),
                                       modify->id_restart_data_global_style("fdem/packing", 0)).c_str());
  return nullptr;
}

void record_packing(LAMMPS* lmp, double thickness, double density, const std::string& source) {
  FixFdemPacking* fix = find_packing_record(lmp);
  if (!fix) {
    std::string id = FixFdemPacking::kDefaultId, group = "all", style = "fdem/packing";
    std::vector<char*> args = {&id[0], &group[0], &style[0]};
    lmp->modify->add_fix(static_cast<int>(args.size()), args.data());
    fix = static_cast<FixFdemPacking*>(lmp->modify->find_fix_style_strict("fdem/packing", 0));
  }
  fix->record(thickness, density, source);
}

namespace {
double sample_value(LAMMPS* lmp, const char* style, const char* key, std::optional<double> given,
                    double (FixFdemPacking::*value)() const) {
  const FixFdemPacking* fix = find_packing_record(lmp);
  std::optional<double> recorded;
  std::string from;
  if (fix && fix->has_record()) {
    recorded = (fix->*value)();
    from = fix->source();
  }
  return fdem::call_core(lmp, FLERR, fdem::FailingRanks::kAll, "",
                         [&] { return resolve_sample_value(style, key, given, recorded, from); });
}
}  // namespace

double sample_thickness(LAMMPS* lmp, const char* style, std::optional<double> given) {
  return sample_value(lmp, style, "thickness", given, &FixFdemPacking::thickness);
}

double sample_density(LAMMPS* lmp, const char* style, std::optional<double> given) {
  return sample_value(lmp, style, "density", given, &FixFdemPacking::density);
}

}  // namespace fdem
