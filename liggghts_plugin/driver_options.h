#pragma once
// The command line of liggghts_fdem before LAMMPS reads it (docs/liggghts_fdem.md):
// --version, -h/-help, and the defaults the driver adds so that the input scripts run
// from any folder: `-var scripts DIR` (the folder of the -in script when it holds
// in.fdem_defaults) and the output folder `-var out DIR`, created with its parents.
// LIGGGHTS-free.
#include <string>
#include <vector>

namespace fdem::driver {

struct CommandLine {
  std::vector<std::string> args;  // argv as LAMMPS will get it (args[0]: the program)
  bool help = false;              // -h / -help
  bool version = false;           // --version / -version
  int in_value = -1;              // index in args of the -in / -i file name (-1: stdin)
  bool scripts_given = false;     // -var / -v scripts ...
  int out_value = -1;             // index in args of the first value of -var out (-1: none)
};

// Reads argv the way LAMMPS does (-in/-i FILE, -var/-v NAME VALUE..., ...).
CommandLine scan(int argc, char** argv);

// The input_scripts folder of an installed liggghts_fdem (FDEM_SCRIPTS_FROM_BIN from its
// own folder), if it holds in.fdem_defaults; "" otherwise (e.g. in the build tree).
std::string installed_scripts_dir(const std::string& exe_path);

// The changes the driver makes to the command line before LAMMPS reads it:
//  * -in NAME that does not exist, a bare file name, found in `installed` (the installed
//    input scripts): -in installed/NAME;
//  * no -var scripts and the -in file's folder holds in.fdem_defaults: -var scripts with
//    that folder (absolute), so that its includes are found from any working folder.
// Returns the folder given as scripts ("" if none was added).
std::string add_script_defaults(CommandLine& cl, const std::string& installed);

// mkdir -p DIR: "" on success (or if it exists as a folder), else why not.
std::string make_directories(const std::string& dir);

// The project's styles as (kind, name), kind fix, compute, pair or command: those the
// last fdem::register_fdem_styles registered (style_registration.cpp), for -h.
std::vector<std::pair<std::string, std::string>> fdem_styles();

// The -h section of the project's styles, in LAMMPS's layout.
std::string styles_help(const std::vector<std::pair<std::string, std::string>>& styles);

}  // namespace fdem::driver
