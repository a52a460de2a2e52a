// The one place where the project's styles are added to Debian's libliggghts.
//
// The packaged library has no plugin API: Modify::fix_map, Modify::compute_map and
// Input::command_map are private std::map<std::string, Creator>* members. Standard C++
// allows naming a private member in the template arguments of an *explicit
// instantiation* (access checks do not apply there, [temp.spec]/6), so the template
// below captures the member pointers once and hands them out through a friend function.
// If LIGGGHTS ever changes the member types, this file stops compiling instead of
// misbehaving at run time.
//
// The style headers follow the LAMMPS convention (FixStyle/ComputeStyle/CommandStyle
// blocks under FIX_CLASS/COMPUTE_CLASS/COMMAND_CLASS), so they are included a second time
// below to expand those blocks into map insertions, exactly as LAMMPS's style_*.h do.
#include "liggghts_plugin/style_registration.h"

#include "liggghts_plugin/driver_options.h"

#include "liggghts_plugin/compute_fdem_dtcrit.h"
#include "liggghts_plugin/compute_fdem_micro.h"
#include "liggghts_plugin/compute_fdem_stress.h"
#include "liggghts_plugin/compute_fdem_stress_virial.h"
#include "liggghts_plugin/fdem_check_settings.h"
#include "liggghts_plugin/fdem_insert.h"
#include "liggghts_plugin/fdem_neighbor.h"
#include "liggghts_plugin/fdem_integrator.h"
#include "liggghts_plugin/fdem_restart_file.h"
#include "liggghts_plugin/fdem_run_blocks.h"
#include "liggghts_plugin/fix_fdem_biaxial.h"
#include "liggghts_plugin/fix_fdem_corner_ghost_reset.h"
#include "liggghts_plugin/fix_fdem_neighbor_trigger.h"
#include "liggghts_plugin/fix_fdem_csv.h"
#include "liggghts_plugin/fix_fdem_damping.h"
#include "liggghts_plugin/fix_fdem_dump.h"
#include "liggghts_plugin/fix_fdem_nve_disc.h"
#include "liggghts_plugin/fix_fdem_packing.h"
#include "liggghts_plugin/fix_fdem_quasistatic.h"
#include "liggghts_plugin/fix_fdem_restart.h"
#include "liggghts_plugin/fix_fdem_rigid2d.h"
#include "liggghts_plugin/fix_fdem_rotation.h"
#include "liggghts_plugin/fix_fdem_vtk.h"
#include "liggghts_plugin/pair_gran_fdem.h"

#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace LAMMPS_NS;

using FixCreator = Fix* (*)(LAMMPS*, int, char**);
using ComputeCreator = Compute* (*)(LAMMPS*, int, int, char**);
using CommandCreator = void (*)(LAMMPS*, int, char**);

// Tag types naming the member pointer each private map needs.
struct FixMapTag { using type = std::map<std::string, FixCreator>* Modify::*; };
struct ComputeMapTag { using type = std::map<std::string, ComputeCreator>* Modify::*; };
struct CommandMapTag { using type = std::map<std::string, CommandCreator>* Input::*; };

template <class Tag>
struct MemberPointer {
  static typename Tag::type value;
};
template <class Tag>
typename Tag::type MemberPointer<Tag>::value;

// Explicit instantiation runs the constructor of a static object that stores the member
// pointer before main() starts.
template <class Tag, typename Tag::type Member>
struct Capture {
  Capture() { MemberPointer<Tag>::value = Member; }
  static Capture instance;
};
template <class Tag, typename Tag::type Member>
Capture<Tag, Member> Capture<Tag, Member>::instance;

template struct Capture<FixMapTag, &Modify::fix_map>;
template struct Capture<ComputeMapTag, &Modify::compute_map>;
template struct Capture<CommandMapTag, &Input::command_map>;

// liggghts_fdem -h: LAMMPS's own help (private LAMMPS::help), before the project's styles.
struct HelpTag { using type = void (LAMMPS::*)(); };
template struct Capture<HelpTag, &LAMMPS::help>;

template <class T>
Fix* make_fix(LAMMPS* lmp, int narg, char** arg) { return new T(lmp, narg, arg); }

template <class T>
Compute* make_compute(LAMMPS* lmp, int iarg, int narg, char** arg) {
  return new T(lmp, iarg, narg, arg);  // LIGGGHTS computes take iarg by reference
}

template <class T>
Pair* make_pair(LAMMPS* lmp) { return new T(lmp); }

template <class T>
void run_command(LAMMPS* lmp, int narg, char** arg) {
  T cmd(lmp);
  cmd.command(narg, arg);
}

// The styles the last register_fdem_styles added, in its order.
std::vector<std::pair<std::string, std::string>>& registered_styles() {
  static std::vector<std::pair<std::string, std::string>> styles;
  return styles;
}

}  // namespace

namespace fdem {

void register_fdem_styles(LAMMPS_NS::LAMMPS* lmp) {
  // The project's neighbour-list builds (before any input sets the neighbour settings).
  use_fdem_neighbor(lmp);
  auto& fixes = *(lmp->modify->*MemberPointer<FixMapTag>::value);
  auto& computes = *(lmp->modify->*MemberPointer<ComputeMapTag>::value);
  auto& commands = *(lmp->input->*MemberPointer<CommandMapTag>::value);
  auto& pairs = *lmp->force->pair_map;  // public in Force
  // What is registered, by kind and name, for liggghts_fdem -h (driver::fdem_styles).
  auto& registered = registered_styles();
  registered.clear();

#define FIX_CLASS
#define FixStyle(key, Class) fixes[#key] = &make_fix<Class>; registered.emplace_back("fix", #key);
#include "liggghts_plugin/fix_fdem_biaxial.h"
#include "liggghts_plugin/fix_fdem_corner_ghost_reset.h"
#include "liggghts_plugin/fix_fdem_neighbor_trigger.h"
#include "liggghts_plugin/fix_fdem_csv.h"
#include "liggghts_plugin/fix_fdem_damping.h"
#include "liggghts_plugin/fix_fdem_dump.h"
#include "liggghts_plugin/fix_fdem_nve_disc.h"
#include "liggghts_plugin/fix_fdem_packing.h"
#include "liggghts_plugin/fix_fdem_quasistatic.h"
#include "liggghts_plugin/fix_fdem_restart.h"
#include "liggghts_plugin/fix_fdem_rigid2d.h"
#include "liggghts_plugin/fix_fdem_rotation.h"
#include "liggghts_plugin/fix_fdem_vtk.h"
#undef FixStyle
#undef FIX_CLASS

#define COMPUTE_CLASS
#define ComputeStyle(key, Class) computes[#key] = &make_compute<Class>; registered.emplace_back("compute", #key);
#include "liggghts_plugin/compute_fdem_dtcrit.h"
#include "liggghts_plugin/compute_fdem_micro.h"
#include "liggghts_plugin/compute_fdem_stress.h"
#include "liggghts_plugin/compute_fdem_stress_virial.h"
#undef ComputeStyle
#undef COMPUTE_CLASS

#define PAIR_CLASS
#define PairStyle(key, Class) pairs[#key] = &make_pair<Class>; registered.emplace_back("pair", #key);
#include "liggghts_plugin/pair_gran_fdem.h"
#undef PairStyle
#undef PAIR_CLASS

#define COMMAND_CLASS
#define CommandStyle(key, Class) commands[#key] = &run_command<Class>; registered.emplace_back("command", #key);
#include "liggghts_plugin/fdem_check_settings.h"
#include "liggghts_plugin/fdem_insert.h"
#include "liggghts_plugin/fdem_integrator.h"
#include "liggghts_plugin/fdem_restart_file.h"
#include "liggghts_plugin/fdem_run_blocks.h"
#undef CommandStyle
#undef COMMAND_CLASS
}

void print_liggghts_help(LAMMPS_NS::LAMMPS* lmp) { (lmp->*MemberPointer<HelpTag>::value)(); }

namespace driver {

std::vector<std::pair<std::string, std::string>> fdem_styles() { return registered_styles(); }

}  // namespace driver

}  // namespace fdem
