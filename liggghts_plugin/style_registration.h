#pragma once
// Adds the project's styles (fdem/...) to a LAMMPS instance of Debian's libliggghts.
namespace LAMMPS_NS { class LAMMPS; }

namespace fdem {
void register_fdem_styles(LAMMPS_NS::LAMMPS* lmp);
// LAMMPS's own -h text (the private LAMMPS::help), on lmp->screen.
void print_liggghts_help(LAMMPS_NS::LAMMPS* lmp);
}
