// liggghts_fdem: the stock LIGGGHTS driver plus the project's styles. Command-line
// options (-in, -var, -log, -echo, -screen, ...) are parsed by LAMMPS itself, so it
// behaves like /usr/bin/liggghts for any input script, with these additions
// (docs/liggghts_fdem.md):
//   --version        the project's version and LIGGGHTS's;
//   -h, -help        LIGGGHTS's help and the project's styles, without a log file;
//   -in FILE         without -var scripts, FILE's folder is the scripts folder when it
//                    holds in.fdem_defaults (the includes are found from any folder); a
//                    bare name not in the working folder is looked up among the installed
//                    input scripts (PREFIX/share/fourierdem/input_scripts);
//   -var out DIR     DIR is created with its parents before the script runs, or the run
//                    is refused with the reason.
#include "liggghts_plugin/driver_options.h"
#include "liggghts_plugin/style_registration.h"
#include "liggghts_plugin/style_timer.h"

#include "fdem_version.h"

#include "input.h"
#include "lammps.h"
#include "universe.h"
#include "version.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

// LIGGGHTS reports an error found on one rank (error->one: "Neighbor list overflow", a
// file that cannot be opened) by printing it to the screen (not to the log file) and
// calling MPI_Abort, which ends the process with the screen and the log still in their
// buffers: the run stopped and said nothing. This MPI_Abort flushes every stream first
// (the MPI profiling interface: PMPI_Abort is the library's own). libliggghts's calls
// resolve to it, as the executable's definitions come first.
extern "C" int MPI_Abort(MPI_Comm comm, int errorcode) {
  std::fflush(nullptr);
  return PMPI_Abort(comm, errorcode);
}

namespace {

// A LAMMPS instance that writes nothing (no log.liggghts, no screen) until told to.
LAMMPS_NS::LAMMPS* quiet_lammps(const char* program) {
  static char none[] = "none";
  static char log_opt[] = "-log", screen_opt[] = "-screen", nocite[] = "-nocite";
  char* args[] = {const_cast<char*>(program), log_opt, none, screen_opt, none, nocite, nullptr};
  return new LAMMPS_NS::LAMMPS(6, args, MPI_COMM_WORLD);
}

std::string liggghts_version(LAMMPS_NS::LAMMPS* lmp) {
  return lmp->universe->version ? lmp->universe->version : "unknown";
}

// A string every rank agrees on: rank 0's.
std::string from_rank0(std::string s) {
  int n = static_cast<int>(s.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  s.resize(n);
  MPI_Bcast(s.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  fdem::driver::CommandLine cl = fdem::driver::scan(argc, argv);

  if (cl.version || cl.help) {
    LAMMPS_NS::LAMMPS* lmp = quiet_lammps(argv[0]);
    fdem::register_fdem_styles(lmp);
    if (me == 0) {
      const std::string installed = fdem::driver::installed_scripts_dir("/proc/self/exe");
      if (cl.version) {
        std::printf("%s\nLIGGGHTS (%s), LAMMPS %s\ninput scripts: %s\n",
                    fdem::version_line("liggghts_fdem").c_str(), liggghts_version(lmp).c_str(),
                    LAMMPS_VERSION,
                    installed.empty() ? "not installed (the folder of the -in script, or -var scripts)"
                                      : installed.c_str());
      } else {
        std::printf("%s\nLIGGGHTS (%s)\n", fdem::version_line("liggghts_fdem").c_str(),
                    liggghts_version(lmp).c_str());
        lmp->screen = stdout;
        fdem::print_liggghts_help(lmp);
        lmp->screen = nullptr;
        std::fputs(fdem::driver::styles_help(fdem::driver::fdem_styles()).c_str(), stdout);
        std::printf("\nInput scripts: -in FILE finds its includes in FILE's folder (else -var scripts DIR)%s%s\n",
                    installed.empty() ? "" : "; installed: ", installed.c_str());
      }
      std::fflush(stdout);
    }
    delete lmp;
    MPI_Finalize();
    return 0;
  }

  // Defaults of the input scripts and the output folder, decided on rank 0: every rank
  // gets rank 0's command line.
  std::string joined, out_error;
  if (me == 0) {
    fdem::driver::add_script_defaults(cl, fdem::driver::installed_scripts_dir("/proc/self/exe"));
    if (cl.out_value >= 0) out_error = fdem::driver::make_directories(cl.args[cl.out_value]);
    for (const std::string& a : cl.args) joined += a + '\0';
  }
  joined = from_rank0(joined);
  out_error = from_rank0(out_error);
  if (!out_error.empty()) {
    if (me == 0)
      std::fprintf(stderr, "liggghts_fdem: cannot create the output folder '%s' (-var out): %s\n",
                   cl.args[cl.out_value].c_str(), out_error.c_str());
    MPI_Finalize();
    return 1;
  }
  cl.args.clear();
  for (std::size_t start = 0, end; (end = joined.find('\0', start)) != std::string::npos; start = end + 1)
    cl.args.push_back(joined.substr(start, end - start));

  std::vector<char*> args;
  for (std::string& a : cl.args) args.push_back(a.data());
  args.push_back(nullptr);
  auto* lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()) - 1, args.data(), MPI_COMM_WORLD);
  fdem::register_fdem_styles(lmp);
  lmp->input->file();
  // For bench/bench_plugin.sh: time spent in the project's styles.
  if (std::getenv("FDEM_STYLE_TIMES")) fdem::report_style_times(MPI_COMM_WORLD, stdout);
  delete lmp;
  MPI_Finalize();
  return 0;
}
