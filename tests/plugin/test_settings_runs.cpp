// liggghts_fdem runs of the command line's -var options (fdem/check_settings) and of the
// error path (liggghts_plugin/liggghts_interposed.cpp): refusals before anything runs,
// errors that reach the log file without a screen, and no freed bytes after a message.
// Each run stops within a second: no packing is ever read.
#include "run_helpers.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using fdem::test::slurp;
using fdem::test::work_dir;
using fdem::test::write_text;

struct DriverRun {
  int exit_code = -1;
  std::string output, log;
};

// FDEM_DRIVER `args` -log LOG in the source folder (np > 1: under mpirun), `env` before it.
DriverRun run(const std::string& args, const std::string& log, int np = 1, const std::string& env = "") {
  std::remove(log.c_str());
  std::string cmd = "cd '" FDEM_SOURCE_DIR "' && " + env + " ";
  if (np > 1) cmd += "mpirun -np " + std::to_string(np) + " --oversubscribe --allow-run-as-root ";
  cmd += "'" FDEM_DRIVER "' " + args + " -log '" + log + "' 2>&1";
  DriverRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + cmd);
  char buf[4096];
  while (fgets(buf, sizeof buf, pipe)) r.output += buf;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.log = slurp(log);
  return r;
}

// in.biaxial on a packing that does not exist: fdem/check_settings must stop it first.
std::string biaxial(const std::string& dir, const std::string& vars) {
  return "-in input_scripts/in.biaxial -var packing '" + dir + "/no_packing' -var out '" + dir + "/out' " + vars;
}

// A run refused before the packing is read, naming every one of `messages` in its log.
void expect_refused_naming(const DriverRun& r, std::initializer_list<const char*> messages) {
  EXPECT_NE(r.exit_code, 0);
  for (const char* what : messages) EXPECT_NE(r.log.find(what), std::string::npos) << what << "\n" << r.log;
  EXPECT_EQ(r.log.find("\nfdem/insert"), std::string::npos) << "ran past the check:\n" << r.log;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(PluginSettings, UnknownRepeatedAndPackingVarsAreRefusedBeforeAnythingRuns) {
  const std::string dir = work_dir("settings_vars");
  const DriverRun r = run(biaxial(dir, "-var target_strian 0.1 -var thickness 0.01 -var density 2600 "
                                 "-var dt_safety 0.2 -var dt_safety 0.3 -var resume x.restart"),
                    dir + "/log");
  expect_refused_naming(
      r, {"-var target_strian '0.1': the input script has no setting target_strian (the closest is target_strain)",
          "-var thickness '0.01': the sample's thickness is the packing's",
          "-var density '2600': the sample's grain density is the packing's",
          "-var dt_safety given 2 times ('0.2', '0.3')",
          // in.biaxial starts from a packing: resume is in.biaxial_resume's.
          "-var resume 'x.restart': the input script has no setting resume"});
  // in.biaxial_resume defines resume and packing (old restart files) itself.
  const DriverRun resumed = run("-in input_scripts/in.biaxial_resume -var resume '" + dir +
                              "/none.restart' -var packing '" + dir + "' -var out '" + dir +
                              "/out' -var mu_sheer 0.3",
                          dir + "/log_resume");
  EXPECT_NE(resumed.exit_code, 0);
  EXPECT_NE(resumed.log.find("-var mu_sheer '0.3': the input script has no setting mu_sheer (the closest is "
                             "mu_shear)"), std::string::npos) << resumed.log;
  EXPECT_EQ(resumed.log.find("-var resume '"), std::string::npos) << resumed.log;
  EXPECT_EQ(resumed.log.find("-var packing '"), std::string::npos) << resumed.log;
  EXPECT_EQ(resumed.log.find("\nread_restart"), std::string::npos) << "ran past the check:\n" << resumed.log;
}

// The loading path's settings (issue 31): a loading that is not built, a cyclic amplitude
// or a number of cycles <= 0, each named with its value before the packing is read.
TEST(PluginSettings, ContradictoryLoadingSettingsAreRefusedBeforeAnythingRuns) {
  const std::string dir = work_dir("settings_loading");
  const DriverRun r = run(biaxial(dir, "-var loading stress_path -var cyclic_amplitude 0 -var cyclic_cycles 0 "
                                 "-var cyclic_drainage partly"),
                          dir + "/log");
  expect_refused_naming(
      r, {"setting loading = 'stress_path' (loading path of the shear): not one of the choices; allowed: one of "
        "drained, undrained, cyclic",
        "setting cyclic_amplitude = '0' (axial strain amplitude of the cycles): out of range; allowed: in (0, 0.5]",
        "setting cyclic_cycles = '0' (number of strain cycles): out of range",
        "setting cyclic_drainage = 'partly'"});
}

TEST(PluginSettings, ErrorsReachTheLogWithoutAScreen) {
  const std::string dir = work_dir("settings_no_screen");
  // The include of in.fdem_contact_loop_foo failed in LIGGGHTS's include (error->one, on
  // the screen only): fdem/check_settings refuses the value first.
  const DriverRun r = run(biaxial(dir, "-var contact_loop foo -screen none"), dir + "/log");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.log.find("setting contact_loop = 'foo' (force loop of the contacts): not one of the choices; "
                       "allowed: one of lean, packaged"), std::string::npos) << r.log;
  // Any error found on one rank (error->one) reaches the log too: LIGGGHTS's own (an
  // include that cannot be opened) and the project's, on 1 and 2 ranks.
  write_text(dir + "/in.include", "include " + dir + "/in.missing\n");
  const DriverRun inc = run("-in '" + dir + "/in.include' -screen none", dir + "/log_include");
  EXPECT_NE(inc.exit_code, 0);
  EXPECT_NE(inc.log.find("ERROR on proc 0: Cannot open input script " + dir + "/in.missing"), std::string::npos)
      << inc.log;
  write_text(dir + "/in.csv", fdem::test::kScriptFailingOnOneRank);
  for (int np : {1, 2}) {
    const DriverRun csv = run("-in '" + dir + "/in.csv' -screen none", dir + "/log_csv", np);
    EXPECT_NE(csv.exit_code, 0);
    EXPECT_NE(csv.log.find("ERROR on proc 0: fix fdem/csv: cannot open '/nonexistent_fdem_dir/x.csv.part'"),
              std::string::npos) << np << " ranks:\n" << csv.log << csv.output;
  }
}

// LIGGGHTS's SpecialMessages::generate_message(), called after every error message,
// seeds rand() with time(NULL) and, for 1 or 2 of rand() % 10 + 1, returns the c_str() of
// a destroyed string, printed with " (file:line)" after the message. With time() fixed to
// such a second (FDEM_FIXED_TIME_LIB) it would happen on every run.
TEST(PluginSettings, AnErrorMessageIsNotFollowedByFreedBytes) {
  long t = 1000000;
  for (;; ++t) {
    std::srand(static_cast<unsigned>(t));
    if (std::rand() % 10 + 1 <= 2) break;
  }
  const std::string dir = work_dir("settings_freed_bytes");
  // (A sanitized driver: its runtime is not first in the library list when preloading.)
  const std::string env = "LD_PRELOAD='" FDEM_FIXED_TIME_LIB "' FDEM_FIXED_TIME=" + std::to_string(t) +
                          " ASAN_OPTIONS=\"$ASAN_OPTIONS:verify_asan_link_order=0\"";
  for (const std::string& screen : {"", "-screen none"}) {
    const DriverRun r = run(biaxial(dir, "-var target_strain -1 " + screen), dir + "/log", 1, env);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.log.find("setting target_strain = '-1'"), std::string::npos) << r.log;
    // The message's own " (file:line)" once, in the log and on the screen.
    EXPECT_EQ(count(r.log, "fdem_check_settings.cpp:"), 1u) << r.log;
    if (screen.empty()) EXPECT_EQ(count(r.output, "fdem_check_settings.cpp:"), 1u) << r.output;
  }
}

}  // namespace
