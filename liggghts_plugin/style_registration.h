#pragma once
// Adds the project's styles (fdem/...) to a LAMMPS instance of Debian's libliggghts.
namespace LAMMPS_NS { class LAMMPS; }

namespace fdem {
void register_fdem_styles(LAMMPS_NS::LAMMPS* lmp);
}
