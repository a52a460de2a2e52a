#pragma once
// The integrators of the grains the plugin knows: each a fix that moves the grains as
// bodies and is a GrainBodies (grain_bodies.h), or one of LIGGGHTS's with an adapter.
// fdem/integrator chooses among them by name (docs/fdem_integrator.md) and BodyView
// (body_access.h) finds the run's one among the fixes. A new integrator is its fix's file
// and one row of the table in grain_integrators.cpp (with the style's registration and
// its include file input_scripts/in.fdem_integrator_<name>).
#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class Fix;
class LAMMPS;
}  // namespace LAMMPS_NS

namespace fdem {

class GrainBodies;

struct GrainIntegrator {
  const char* name;      // fdem/integrator MODE, -var integrator, in.fdem_integrator_<name>
  const char* old_name;  // an earlier spelling MODE still accepts, or nullptr
  const char* fix_style;
  bool one_circle_per_grain;  // runs only packings whose every grain is one circle
  bool bodies_in_restart;     // its bodies are global restart data of its fix (how
                              // fdem/integrator recognises it after read_restart)
  // For a fix that is not a GrainBodies itself (LIGGGHTS's own): a view of its bodies.
  std::unique_ptr<GrainBodies> (*adapter)(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::Fix& fix);
};

// In the order fdem/integrator's auto prefers them.
const std::vector<GrainIntegrator>& grain_integrators();
// The integrator of this name or old name, nullptr if none.
const GrainIntegrator* find_grain_integrator(const std::string& name);
// "a, b or c": the names, for messages.
std::string grain_integrator_names();

}  // namespace fdem
