// Functions of libliggghts that liggghts_fdem replaces with its own definitions: each does
// its part, then calls the library's own (found with dlsym(RTLD_NEXT)). The executable's
// definitions come first in the dynamic symbol lookup, so the library's own calls, which
// go through its PLT (Debian's build is not -Bsymbolic), reach them too, as they reach
// main.cpp's MPI_Abort. This file is linked into the executable itself (never through a
// static library, whose member could be left out), and, like liggghts_internals.cpp, is
// written for LIGGGHTS-PUBLIC 3.8.0 only.
//
//  * Error::all, one, fix_error, compute_error, universe_all, universe_one. After the
//    message each calls SpecialMessages::generate_message() (LIGGGHTS's error_special.h),
//    which, when the version string holds "PUBLIC", returns one time in five the c_str()
//    of a std::string destroyed on its return: the error was followed by a line of freed
//    heap bytes and " (file:line)" ("\xb4BKJ\xad U (...fdem_check_settings.cpp:26)"), a
//    read after free. It returns nothing for another version string, so the version is
//    shown without "PUBLIC" from the moment of the error (the run ends there; the banner
//    and the restart files written before keep the real one).
//    Error::one (an error found on one rank: a file that cannot be opened, a neighbour
//    list overflow) writes to the screen only, so with `-screen none` it was lost: it
//    also goes to this rank's log file, and to stderr on a rank that has neither.
//  * Variable::set(NAME, N, VALUES), Input's constructor's call for each -var / -v of the
//    command line, and Variable::set(N, ARGS), the `variable` command: both are recorded
//    (liggghts_interposed.h) for fdem/check_settings, which needs the -var list LAMMPS
//    forgets and the index variables the input script defines.
#include "liggghts_plugin/liggghts_interposed.h"

#include "error.h"
#include "lammps.h"
#include "universe.h"
#include "variable.h"
#include "version.h"

#include <dlfcn.h>
#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace {

constexpr std::string_view kAuditedLammpsVersion = "23 Nov 2013";
static_assert(std::string_view(LAMMPS_VERSION) == kAuditedLammpsVersion,
              "liggghts_interposed.cpp was written for LIGGGHTS-PUBLIC 3.8.0 (LAMMPS 23 Nov 2013): "
              "check every replaced function (and its mangled name) against the new sources");

std::vector<fdem::internals::VariableDefinition> g_command_line, g_script;
bool g_reading_command_line = false;

// The library's definition of a function this file replaces (its mangled name).
template <typename F>
F library_definition(const char* symbol) {
  void* f = dlsym(RTLD_NEXT, symbol);
  if (!f) {
    std::fprintf(stderr, "liggghts_fdem: libliggghts has no %s (liggghts_plugin/liggghts_interposed.cpp "
                 "is written for LIGGGHTS-PUBLIC 3.8.0)\n", symbol);
    std::fflush(nullptr);
    PMPI_Abort(MPI_COMM_WORLD, 1);
  }
  return reinterpret_cast<F>(reinterpret_cast<std::uintptr_t>(f));
}

// The version string without "PUBLIC": generate_message() then returns nothing.
void without_special_messages(LAMMPS_NS::Universe* u) {
  static char shown[512];
  if (!u || !u->version || !std::strstr(u->version, "PUBLIC")) return;
  std::snprintf(shown, sizeof shown, "%s", u->version);
  for (char* p = shown; (p = std::strstr(p, "PUBLIC")) != nullptr;) std::memcpy(p, "Public", 6);
  u->version = shown;
}

using Message = void (*)(LAMMPS_NS::Error*, const char*, int, const char*);

}  // namespace

namespace fdem::internals {
const std::vector<VariableDefinition>& command_line_variables() { return g_command_line; }
const std::vector<VariableDefinition>& script_index_variables() { return g_script; }
}  // namespace fdem::internals

namespace LAMMPS_NS {

void Error::all(const char* file, int line, const char* str) {
  static const Message next = library_definition<Message>("_ZN9LAMMPS_NS5Error3allEPKciS2_");
  without_special_messages(universe);
  next(this, file, line, str);
}

void Error::universe_all(const char* file, int line, const char* str) {
  static const Message next = library_definition<Message>("_ZN9LAMMPS_NS5Error12universe_allEPKciS2_");
  without_special_messages(universe);
  next(this, file, line, str);
}

void Error::fix_error(const char* file, int line, Fix* fix, const char* str) {
  using F = void (*)(Error*, const char*, int, Fix*, const char*);
  static const F next = library_definition<F>("_ZN9LAMMPS_NS5Error9fix_errorEPKciPNS_3FixES2_");
  without_special_messages(universe);
  next(this, file, line, fix, str);
}

void Error::fix_error(const char* file, int line, Fix* fix, const char* style, const char* str) {
  using F = void (*)(Error*, const char*, int, Fix*, const char*, const char*);
  static const F next = library_definition<F>("_ZN9LAMMPS_NS5Error9fix_errorEPKciPNS_3FixES2_S2_");
  without_special_messages(universe);
  next(this, file, line, fix, style, str);
}

void Error::compute_error(const char* file, int line, Compute* compute, const char* str) {
  using F = void (*)(Error*, const char*, int, Compute*, const char*);
  static const F next = library_definition<F>("_ZN9LAMMPS_NS5Error13compute_errorEPKciPNS_7ComputeES2_");
  without_special_messages(universe);
  next(this, file, line, compute, str);
}

void Error::one(const char* file, int line, const char* str) {
  static const Message next = library_definition<Message>("_ZN9LAMMPS_NS5Error3oneEPKciS2_");
  without_special_messages(universe);
  int me = 0;
  MPI_Comm_rank(world, &me);
  // The library's writes it to the screen (if this rank has one), then aborts.
  FILE* also = logfile ? logfile : (screen ? nullptr : stderr);
  if (also) {
    std::fprintf(also, "ERROR on proc %d: %s (%s:%d)\n", me, str, file, line);
    std::fflush(also);
  }
  next(this, file, line, str);
}

void Error::universe_one(const char* file, int line, const char* str) {
  static const Message next = library_definition<Message>("_ZN9LAMMPS_NS5Error12universe_oneEPKciS2_");
  without_special_messages(universe);
  FILE* also = universe->ulogfile ? universe->ulogfile : (universe->uscreen ? nullptr : stderr);
  if (also) {
    std::fprintf(also, "ERROR on proc %d: %s (%s:%d)\n", universe->me, str, file, line);
    std::fflush(also);
  }
  next(this, file, line, str);
}

void Variable::set(char* name, int narg, char** arg) {
  using F = void (*)(Variable*, char*, int, char**);
  static const F next = library_definition<F>("_ZN9LAMMPS_NS8Variable3setEPciPS1_");
  g_command_line.push_back({name, std::vector<std::string>(arg, arg + narg)});
  g_reading_command_line = true;  // its own call of set(N, ARGS) below is not the script's
  next(this, name, narg, arg);
  g_reading_command_line = false;
}

void Variable::set(int narg, char** arg) {
  using F = void (*)(Variable*, int, char**);
  static const F next = library_definition<F>("_ZN9LAMMPS_NS8Variable3setEiPPc");
  if (!g_reading_command_line && narg >= 3 && std::strcmp(arg[1], "index") == 0)
    g_script.push_back({arg[0], std::vector<std::string>(arg + 2, arg + narg)});
  next(this, narg, arg);
}

}  // namespace LAMMPS_NS

#if defined(__SANITIZE_ADDRESS__)
// A sanitized liggghts_fdem (tests/sanitize.sh) looks for no leaks: LIGGGHTS and Open MPI
// keep memory to the end of the process, and their frames (no frame pointers, Open MPI's
// components loaded at run time) cannot be named for a suppression. A leak report would
// also end the process at once, without flushing the screen's buffer. ASAN_OPTIONS given
// in the environment still overrides this.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }
#endif
